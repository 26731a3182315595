creepdem_add_tests(creepdem_tests_sweep unit
  test_sweep_definition.cpp
)
creepdem_add_tests(creepdem_tests_sweep_cli cli
  test_sweep_cli.cpp
)
