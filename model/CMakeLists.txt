add_library(capsflow_model
  capsule_model.cpp
  mesh_continuation.cpp
  mesh_transfer.cpp
  rest_state.cpp
  rigid_capsule_velocity.cpp)
target_link_libraries(capsflow_model PUBLIC capsflow_options capsflow_mesh capsflow_membrane capsflow_stokes capsflow_forcing)
target_include_directories(capsflow_model PRIVATE ${LBFGSPP_INCLUDE_DIR})
