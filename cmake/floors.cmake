# Floors: each folder of src/ is one static library that sees the headers of its own folder and of
# the floors it links, and nothing else (docs/dev/architecture.md).
#
# A floor's include directory is a view, build/floors/<folder>/, holding one symbolic link
# <folder> -> src/<folder>. `#include "engine/world.hpp"` therefore resolves only in a target that
# links creepdem_engine (directly or through a floor above it): an upward include does not compile.

# creepdem_add_floor(<folder> [PUBLIC floors/libraries...] [PRIVATE floors/libraries...])
# Creates the target creepdem_<folder>; sources are added by src/<folder>/CMakeLists.txt.
function(creepdem_add_floor folder)
  cmake_parse_arguments(FLOOR "" "" "PUBLIC;PRIVATE" ${ARGN})
  set(target creepdem_${folder})
  add_library(${target} STATIC)
  set(view ${PROJECT_BINARY_DIR}/floors/${folder})
  file(MAKE_DIRECTORY ${view})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${folder} ${view}/${folder} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${view})
  target_link_libraries(${target} PUBLIC ${FLOOR_PUBLIC} PRIVATE ${FLOOR_PRIVATE})
  creepdem_set_warnings(${target})
  creepdem_set_sanitizers(${target})
  if(CREEPDEM_UNITY_FLOORS)
    # Eight sources per translation unit (the sanitizer build: compile time, not speed, is what counts).
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()
