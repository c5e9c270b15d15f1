# The TOML reading shared by the simulation, theory and sweep configurations (io/toml_reader.hpp).
add_library(capsflow_toml_reader toml_reader.cpp)
target_link_libraries(capsflow_toml_reader PUBLIC capsflow_options PkgConfig::TOMLPP)

add_library(capsflow_io
  simulation_config.cpp
  config_schema.cpp
  level_resolution.cpp
  hdf5_file.cpp
  snapshot_writer.cpp
  checkpoint.cpp
  trajectory_writer.cpp
  json_writer.cpp
  csv.cpp)
target_include_directories(capsflow_io PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(capsflow_io PUBLIC capsflow_options capsflow_base capsflow_mesh capsflow_forcing capsflow_time capsflow_toml_reader ${HDF5_C_LIBRARIES} PRIVATE PkgConfig::TOMLPP)
