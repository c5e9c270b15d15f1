add_library(capsflow_mesh
  axis.cpp
  icosphere.cpp
  isotropic_spheroid.cpp
  delaunay_flips.cpp
  geometry.cpp
  mesh_quality.cpp
  topology.cpp
  node_corners.cpp
  mesh_io.cpp
  consistent_density.cpp
  point_surface_distance.cpp)
target_link_libraries(capsflow_mesh PUBLIC capsflow_base capsflow_options)
