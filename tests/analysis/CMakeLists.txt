# fontconfig only for FcFini() at the end of the tests (the rose diagram draws text):
# ../render/render_test_main_env.cpp, so that LeakSanitizer reports only leaks of our own code.
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
creepdem_add_tests(creepdem_tests_analysis unit
  test_principal_axis.cpp
  test_crack_clusters.cpp
  test_wing_cracks.cpp
  test_crack_pattern.cpp
  test_crack_log_csv.cpp
  test_creep_displacement.cpp
  ../render/render_test_main_env.cpp
)
target_link_libraries(creepdem_tests_analysis PRIVATE PkgConfig::FONTCONFIG PkgConfig::CAIRO)
