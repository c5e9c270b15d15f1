capsflow_add_test(mesh_unit_tests LABEL unit
  SOURCES icosphere_test.cpp isotropic_spheroid_test.cpp mesh_io_test.cpp node_corners_test.cpp
  LIBS capsflow_mesh)
capsflow_add_test(mesh_verification_tests LABEL verification
  SOURCES geometry_convergence_test.cpp consistent_density_test.cpp point_surface_distance_test.cpp
  LIBS capsflow_mesh capsflow_stokes)
