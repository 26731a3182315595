# A scenario file to a finished run: builds the world or obtains the specimen, runs the protocol.
target_sources(creepdem_run PRIVATE
  run_scenario.cpp
  resume.cpp
  branch.cpp
  strength_first.cpp
)
