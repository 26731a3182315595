creepdem_add_tests(test_lab unit
  test_lab_curve.cpp
  test_load_stages.cpp
  test_superposition.cpp
  test_error_metrics.cpp
  test_creep_fit.cpp
  test_creep_life.cpp
  test_curve_compare.cpp
)
creepdem_add_tests(test_lab_cli cli
  test_cli_fit_compare.cpp
)
creepdem_add_tests(test_lab_physics physics
  test_fit_coverage.cpp
)
