capsflow_add_test(model_integration_tests LABEL integration
  SOURCES capsule_model_test.cpp potential_energy_test.cpp rest_state_test.cpp
    mesh_continuation_test.cpp mesh_transfer_test.cpp rigid_capsule_velocity_test.cpp rkc_capsule_order_test.cpp
    time_step_stability_test.cpp
  LIBS capsflow_run)
capsflow_add_test(model_unit_tests LABEL unit
  SOURCES capsule_state_test.cpp
  LIBS capsflow_model)
