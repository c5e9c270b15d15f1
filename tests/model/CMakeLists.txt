capsflow_add_test(model_integration_tests LABEL integration
  SOURCES capsule_model_test.cpp potential_energy_test.cpp rigid_capsule_velocity_test.cpp
  LIBS capsflow_run)
