target_sources(creepdem_io PRIVATE
  plot.cpp
  # Output layer: history.csv, summary.json, VTK snapshots, progress (docs/output-files.md).
  base64.cpp
  table_reader.cpp
  csv_reader.cpp
  duration_text.cpp
  fnv1a.cpp
  history_table.cpp
  json_summary.cpp
  periodic_flusher.cpp
  progress.cpp
  pvd_series.cpp
  seconds_clock.cpp
  text_file.cpp
  vtk_writer.cpp
  xml_text.cpp
)
