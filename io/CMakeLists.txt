add_library(capsflow_io
  simulation_config.cpp
  hdf5_file.cpp
  snapshot_writer.cpp
  checkpoint.cpp
  trajectory_writer.cpp
  json_writer.cpp
  csv.cpp)
target_include_directories(capsflow_io PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(capsflow_io PUBLIC capsflow_options capsflow_base capsflow_mesh capsflow_forcing capsflow_time ${HDF5_C_LIBRARIES} PRIVATE PkgConfig::TOMLPP)
