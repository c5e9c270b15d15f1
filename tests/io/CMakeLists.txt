capsflow_add_test(io_unit_tests LABEL unit
  SOURCES simulation_config_test.cpp toml_reader_test.cpp hdf5_file_test.cpp csv_test.cpp
          trajectory_writer_test.cpp snapshot_writer_test.cpp
  LIBS capsflow_io)

add_test(NAME io.DryRunChecksWhatTheRunChecks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dry_run_test.sh $<TARGET_FILE:capsflow>)
add_test(NAME reference.DocsAreCurrent
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reference_docs_test.sh $<TARGET_FILE:capsflow> ${PROJECT_SOURCE_DIR})
capsflow_isolate_cache()
