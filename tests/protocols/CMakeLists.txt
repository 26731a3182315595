creepdem_add_tests(creepdem_tests_protocols unit
  test_uniaxial_analysis.cpp
  test_creep_stages.cpp
  test_servo.cpp
  test_bond_events.cpp
  test_load_ramp_locator.cpp
  test_ramp_progress.cpp
  test_failed_step_memory.cpp
  test_load_predictor.cpp
)
creepdem_add_tests(creepdem_tests_protocols_physics physics
  test_uniaxial_run.cpp
  test_flaws.cpp
  test_flawed_ucs.cpp
  test_lab_stages.cpp
  test_bond_increments.cpp
)
creepdem_add_tests(creepdem_tests_creep_physics physics
  test_creep_run.cpp
)
creepdem_add_tests(creepdem_tests_implicit_creep physics
  test_implicit_creep.cpp
  test_wave_transit.cpp
)
creepdem_add_tests(creepdem_tests_creep_implicit_physics physics
  test_creep_implicit_run.cpp
)
creepdem_add_tests(creepdem_tests_uniaxial_physical_time physics
  test_uniaxial_physical_time.cpp
)
creepdem_add_tests(creepdem_tests_creep_implicit_vs_explicit physics
  test_creep_implicit_vs_explicit.cpp
)
creepdem_add_tests(creepdem_tests_creep_implicit_failure_timing physics
  test_creep_implicit_failure_timing.cpp
)
