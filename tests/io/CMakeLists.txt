creepdem_add_tests(creepdem_tests_io unit
  test_base64.cpp
  test_csv_reader.cpp
  test_duration_text.cpp
  test_history_table.cpp
  test_interrupt.cpp
  test_json_summary.cpp
  test_periodic_flusher.cpp
  test_progress.cpp
  test_pvd_series.cpp
  test_vtk_writer.cpp
)
