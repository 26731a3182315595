# What a run leaves in its output directory: history.csv, summary.json, ParaView series, pictures
# of the world (docs/output-files.md).
target_sources(creepdem_record PRIVATE
  run_recorder.cpp
  world_snapshot.cpp
  world_pictures.cpp
  checkpoint_file.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp
)

# The commit stamp is regenerated on every build; its file changes only with the commit
# (cmake/build_commit.cmake), so an unchanged checkout recompiles nothing.
add_custom_target(creepdem_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp
  COMMENT "creepdem: build commit stamp"
  VERBATIM)
add_dependencies(creepdem_record creepdem_build_commit)
