creepdem_add_tests(test_calibrate unit
  test_secant_calibration.cpp
  test_creep_calibration.cpp
  test_creep_verification.cpp
)
creepdem_add_tests(test_calibrate_cli cli
  test_cli_calibrate.cpp
  test_cli_calibrate_creep.cpp
)
