creepdem_add_tests(creepdem_tests_cli_run cli
  test_run_cli.cpp
)
creepdem_add_tests(creepdem_tests_cli_compose cli
  test_compose_cli.cpp
)
# The test reads back the PNGs it makes with cairo.
target_link_libraries(creepdem_tests_cli_compose PRIVATE PkgConfig::CAIRO)
creepdem_add_tests(creepdem_tests_cli_checkpoint cli
  test_checkpoint_cli.cpp
)
