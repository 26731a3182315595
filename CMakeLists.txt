cmake_minimum_required(VERSION 3.25)
project(creepdem VERSION 0.1.0 LANGUAGES CXX)

# Release by default: a user's first run should be fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CREEPDEM_TESTS    "Build the GoogleTest suite"                     ${PROJECT_IS_TOP_LEVEL})
option(CREEPDEM_BENCH    "Build the Google Benchmark target"              ${PROJECT_IS_TOP_LEVEL})
option(CREEPDEM_SANITIZE "Build with AddressSanitizer + UBSan (Debug use)" OFF)
option(CREEPDEM_WERROR   "Treat warnings as errors"                       OFF)
option(CREEPDEM_PYTHON   "Build the Python package (pybind11)"            ${PROJECT_IS_TOP_LEVEL})
option(CREEPDEM_MPI      "Sweeps over Open MPI ranks (when libopenmpi-dev is installed)" ON)
option(CREEPDEM_UNITY_FLOORS "Compile each floor of src/ as one unity unit" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(cereal REQUIRED)
if(CREEPDEM_MPI)
  find_package(MPI COMPONENTS CXX)  # optional: without it everything but `mpirun creepdem sweep` builds
endif()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

if(CREEPDEM_PYTHON)
  # The floors are linked into the Python module too: position-independent code. No semantic
  # interposition keeps the optimiser free to inline across functions as in a non-PIC build.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
  # Debian's interpreter: numpy, pytest and matplotlib come from its packages (scripts/setup.sh).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
endif()

include(cmake/floors.cmake)
add_subdirectory(src)

add_executable(creepdem)
add_subdirectory(apps/creepdem)
target_link_libraries(creepdem PRIVATE creepdem_lib CLI11::CLI11)
target_compile_definitions(creepdem PRIVATE CREEPDEM_VERSION="${PROJECT_VERSION}")
creepdem_set_warnings(creepdem)
creepdem_set_sanitizers(creepdem)

if(CREEPDEM_PYTHON)
  add_subdirectory(python)
endif()

if(CREEPDEM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(CREEPDEM_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
