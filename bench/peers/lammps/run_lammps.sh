#!/usr/bin/env bash
# LAMMPS peer benchmark.  usage: run_lammps.sh [small|large] [nprocs] [nsteps]
# nprocs = MPI ranks (this Debian build has no OPENMP package; "2 threads" == mpirun -np 2).
# env PLATEN=wall (default) | rows  -> see in.uniaxial
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
size="${1:-small}"; np="${2:-1}"; nsteps="${3:-2000}"; nwarm=200
spec="$("$here/../common/specimen.sh" "$size")"
H=$(head -1 "$spec" | awk '{print $4}')
work="${PEER_BENCH_CACHE:-$HOME/.cache/creepdem_peer_bench}/lammps_$size"; mkdir -p "$work"
data="$work/spec.data"
if [ ! -s "$data" ] || [ "$spec" -nt "$data" ] || [ "$here/pack2lammps.py" -nt "$data" ] || [ "$0" -nt "$data" ]; then
  python3 "$here/pack2lammps.py" "$spec" "$data" 8.75e6 5e-8 >&2   # K = kn/2 -> bond stiffness 2K = kn; r0 bins 0.05 um
fi
cd "$work"
export OMP_NUM_THREADS=1
t0=$(date +%s.%N)
mpirun --allow-run-as-root --oversubscribe -np "$np" --bind-to core lmp -nocite -log log.lammps -screen none \
  -in "$here/in.uniaxial" -var data "$data" -var nsteps "$nsteps" -var nwarm $nwarm -var vp 0.05 -var H "$H" -var here "$here" -var platen "${PLATEN:-wall}"
t1=$(date +%s.%N)
# 2nd "Loop time" line = the timed run (1st = run 0, then warm-up)
loop=$(grep "^Loop time" log.lammps | sed -n 3p | awk '{print $4}')
natoms=$(grep BENCH_END log.lammps | tail -1 | awk '{print $3}')
c2=$(grep BENCH_END log.lammps | tail -1 | awk '{print $5}')
nb=$(grep BENCH_END log.lammps | tail -1 | awk '{print $7}')
python3 - "$loop" "$natoms" "$c2" "$nb" "$nsteps" "$np" "$size" "$(echo "$t1 - $t0" | bc)" "${PLATEN:-wall}" <<'EOF'
import sys
loop, n, c2, nb, steps, np, size, tot, platen = sys.argv[1:]
loop, n, nc, nb, steps = float(loop), int(n), float(c2) / 2, int(nb), int(steps)
print("RESULT peer=lammps%s size=%s np=%s wall_s=%.3f particles=%d bonds=%d touching_contacts=%d steps=%d "
      "particle_steps_per_s=%.4g bond_updates_per_s=%.4g contact_updates_per_s=%.4g total_process_s=%s"
      % ("" if platen == "wall" else "-" + platen, size, np, loop, n, nb, nc, steps, n * steps / loop, nb * steps / loop, (nb + nc) * steps / loop, tot))
EOF
