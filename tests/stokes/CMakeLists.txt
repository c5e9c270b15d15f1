capsflow_add_test(stokes_unit_tests LABEL unit
  SOURCES quadrature_test.cpp single_layer_test.cpp sphere_surface_test.cpp element_grid_test.cpp
          near_neighbour_lists_test.cpp
  LIBS capsflow_stokes)
# The far- and near-field kernels and the close-element filter at every dispatched instruction set (Highway's DisableTargets).
find_package(hwy REQUIRED)
capsflow_add_test(far_field_tests LABEL unit
  SOURCES far_field_test.cpp near_field_test.cpp close_candidates_test.cpp
  LIBS capsflow_stokes hwy::hwy)
# The far-field backend interface: the cpu backend against the single layer's point sum.
capsflow_add_test(far_field_backend_tests LABEL unit
  SOURCES far_field_backend_test.cpp
  LIBS capsflow_stokes)
capsflow_add_test(stokes_verification_tests LABEL verification
  SOURCES single_layer_verification_test.cpp uniform_pressure_test.cpp
  LIBS capsflow_stokes)
capsflow_add_test(stokes_integration_tests LABEL integration
  SOURCES rigid_body_test.cpp iterative_mobility_test.cpp
  LIBS capsflow_stokes)
# The `capsflow rigid` command: JSON output, and a bad option named in the error (exit code 1).
add_test(NAME RigidCommand.JsonHasResistanceRows
  COMMAND capsflow rigid --shape spheroid --aspect 2 --axis x --level 1 --json)
set_tests_properties(RigidCommand.JsonHasResistanceRows PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "\"resistance\": \\[\\[[^]]+\\], \\[")
add_test(NAME RigidCommand.BadLevelNamesTheOption COMMAND capsflow rigid --level 9)
set_tests_properties(RigidCommand.BadLevelNamesTheOption PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "--level must be in \\[0, 4\\]")
add_test(NAME RigidCommand.BadAspectFails COMMAND capsflow rigid --shape spheroid --aspect 0.5)
set_tests_properties(RigidCommand.BadAspectFails PROPERTIES LABELS integration WILL_FAIL TRUE)
# --curved needs a mesh on one sphere: a spheroid is refused with the reason.
add_test(NAME RigidCommand.CurvedSpheroidIsRefused COMMAND capsflow rigid --shape spheroid --curved --level 1)
set_tests_properties(RigidCommand.CurvedSpheroidIsRefused PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "nodes are not on one sphere")
capsflow_isolate_cache()
