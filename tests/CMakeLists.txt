include(GoogleTest)

# One test executable per area. Labels: unit (fast, run under sanitizers in CI), physics (closed-form
# comparisons of whole simulations), cli (runs the creepdem binary), python (pytest on the package), slow.
function(creepdem_test_settings name)
  target_link_libraries(${name} PRIVATE creepdem_lib GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    CREEPDEM_BINARY="$<TARGET_FILE:creepdem>"
    CREEPDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  creepdem_set_warnings(${name})
  creepdem_set_sanitizers(${name})
  # The tests' own code is light (the simulations run in the libraries, built at -O3): -O1 cuts
  # a quarter of their compile time in the release build.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
endfunction()

set(CREEPDEM_TESTS_COMPILED_ALONE
  test_wing_cracks.cpp test_burgers_exponential.cpp test_linear_model.cpp test_parallel_bond.cpp
  test_smooth_joint.cpp test_flaw_scenario.cpp test_cli_calibrate_creep.cpp test_parallel_bond_world.cpp
  test_smooth_joint_world.cpp test_run_cli.cpp test_checkpoint_cli.cpp test_sweep_cli.cpp test_sweep_definition.cpp)

function(creepdem_add_tests name label)
  add_executable(${name} ${ARGN})
  creepdem_test_settings(${name})
  # Eight test files per translation unit: the gtest and project headers are parsed once per batch.
  # Files whose anonymous-namespace helpers share a name with a neighbour's are compiled alone.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  foreach(file ${ARGN})
    get_filename_component(file_name ${file} NAME)
    if(file_name IN_LIST CREEPDEM_TESTS_COMPILED_ALONE)
      set_source_files_properties(${file} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endforeach()
  if(label STREQUAL "cli")
    add_dependencies(${name} creepdem)  # these tests run the binary
  endif()
  if(label STREQUAL "unit")
    set_property(GLOBAL APPEND PROPERTY CREEPDEM_UNIT_TEST_TARGETS ${name})
  endif()
  # Passive OpenMP waiting: ctest runs test processes side by side on 2 cores, and spinning threads
  # of one process would starve the other (a 30x slow-down measured with the default policy).
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE"
                       DISCOVERY_TIMEOUT 120)
endfunction()

add_subdirectory(analytic)
add_subdirectory(lab)
add_subdirectory(calibrate)
add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(specimen)
add_subdirectory(scenario)
add_subdirectory(cli)
add_subdirectory(render)
add_subdirectory(protocols)
add_subdirectory(analysis)
add_subdirectory(compile_checks)
add_subdirectory(regression)
if(CREEPDEM_PYTHON)
  add_subdirectory(python)
endif()

# The unit tests alone: the sanitizer build (scripts/build.sh asan) builds only these.
get_property(unit_targets GLOBAL PROPERTY CREEPDEM_UNIT_TEST_TARGETS)
add_custom_target(creepdem_unit_tests)
add_dependencies(creepdem_unit_tests ${unit_targets})
