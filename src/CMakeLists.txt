# The floors, lowest first (docs/dev/architecture.md). A floor links only floors listed before it:
# PUBLIC where its headers include theirs, PRIVATE where only its sources do.
creepdem_add_floor(core      PUBLIC fmt::fmt cereal::cereal)
creepdem_add_floor(io        PUBLIC creepdem_core nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
creepdem_add_floor(render    PUBLIC creepdem_core PRIVATE PkgConfig::CAIRO)
creepdem_add_floor(analytic  PUBLIC creepdem_core Eigen3::Eigen PRIVATE creepdem_io)
creepdem_add_floor(lab       PUBLIC creepdem_analytic creepdem_io)
creepdem_add_floor(engine    PUBLIC creepdem_core OpenMP::OpenMP_CXX PRIVATE creepdem_io)
creepdem_add_floor(specimen  PUBLIC creepdem_engine PRIVATE creepdem_io)
creepdem_add_floor(scenario  PUBLIC creepdem_specimen PRIVATE creepdem_io)
creepdem_add_floor(analysis  PUBLIC creepdem_scenario creepdem_io PRIVATE creepdem_render)
creepdem_add_floor(record    PUBLIC creepdem_scenario creepdem_io creepdem_render)
creepdem_add_floor(protocols PUBLIC creepdem_record PRIVATE creepdem_analysis)
creepdem_add_floor(run       PUBLIC creepdem_scenario PRIVATE creepdem_protocols)
creepdem_add_floor(calibrate PUBLIC creepdem_lab creepdem_run PRIVATE creepdem_protocols)
creepdem_add_floor(sweep     PUBLIC creepdem_scenario creepdem_io)
if(CREEPDEM_MPI AND MPI_CXX_FOUND)
  foreach(floor sweep calibrate)  # sweeps and calibrations run over the ranks of an mpirun job
    target_link_libraries(creepdem_${floor} PRIVATE MPI::MPI_CXX)
    target_compile_definitions(creepdem_${floor} PRIVATE CREEPDEM_HAVE_MPI)
  endforeach()
endif()
target_compile_definitions(creepdem_record PRIVATE CREEPDEM_VERSION="${PROJECT_VERSION}")

# Each folder lists its own sources in its own CMakeLists.txt (explicit lists, no globbing).
foreach(folder core io render analytic lab engine specimen scenario analysis record protocols run calibrate sweep)
  add_subdirectory(${folder})
endforeach()

# Everything, for the application, the tests and the benchmarks.
add_library(creepdem_lib INTERFACE)
target_link_libraries(creepdem_lib INTERFACE creepdem_calibrate creepdem_protocols creepdem_analysis
                                             creepdem_render creepdem_sweep)
