# What a run leaves in its output directory: history.csv, summary.json, ParaView series, pictures
# of the world (docs/output-files.md).
target_sources(creepdem_record PRIVATE
  run_recorder.cpp
  world_snapshot.cpp
  world_pictures.cpp
  checkpoint_file.cpp
)
