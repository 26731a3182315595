set terminal pngcairo size 1200,800 font ',14'
set output 'fig7a_bbm_pbm.png'
set title "Fig. 7a: the paper's 5 x 24 h creep test in physical time, BBM specimen and its pure parallel-bond twin"
set xlabel 'physical time [h]'
set ylabel 'axial strain [%]'
set key left top box opaque
set grid
plot 'fig7a_bbm_pbm.dat' index 0 with lines lw 2 lc rgb '#1f77b4' title 'BBM (Burgers contacts on the grains of R >= 0.485 mm)', \
     'fig7a_bbm_pbm.dat' index 1 with lines lw 2 dt 2 lc rgb 'black' title 'PBM (every contact a parallel bond)'
