creepdem_add_tests(creepdem_tests_scenario unit
  test_scenario.cpp
  test_flaw_scenario.cpp
  test_overrides.cpp
  test_runnable_checks.cpp
  ../sweep/test_sweep_definition.cpp
)
