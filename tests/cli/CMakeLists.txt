# One executable for the CLI tests that run the binary (one link of the library instead of three).
creepdem_add_tests(creepdem_tests_cli_run cli
  test_run_cli.cpp
  test_checkpoint_cli.cpp
  ../sweep/test_sweep_cli.cpp
)
creepdem_add_tests(creepdem_tests_cli_compose cli
  test_compose_cli.cpp
)
# The test reads back the PNGs it makes with cairo.
target_link_libraries(creepdem_tests_cli_compose PRIVATE PkgConfig::CAIRO)
