target_sources(creepdem_protocols PRIVATE
  settle.cpp
  stages/lab_test.cpp
  stages/relax.cpp
  stages/strain_ramp.cpp
  stages/stress_hold.cpp
  stages/strain_hold.cpp
  stages/unload.cpp
  uniaxial.cpp
  creep_stages.cpp
  rock_setup.cpp
  flaws.cpp
  creep_report.cpp
  creep.cpp
  implicit_creep.cpp
  creep_implicit.cpp
  strain_time_plot.cpp
)
