capsflow_add_test(membrane_unit_tests LABEL unit
  SOURCES constitutive_law_test.cpp in_plane_elasticity_test.cpp helfrich_bending_test.cpp
          tether_springs_test.cpp tether_layout_test.cpp membrane_mechanics_test.cpp
  LIBS capsflow_membrane)
capsflow_add_test(membrane_verification_tests LABEL verification
  SOURCES laplace_law_test.cpp bending_convergence_test.cpp band_weights_test.cpp
  LIBS capsflow_membrane)
