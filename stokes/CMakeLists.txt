add_library(capsflow_stokes
  triangle_quadrature.cpp
  element_integrals.cpp
  element_grid.cpp
  far_field.cpp
  far_field_batch.cpp
  far_field_backend.cpp
  near_field.cpp
  near_neighbour_lists.cpp
  close_candidates.cpp
  polar_rule.cpp
  sphere_surface.cpp
  single_layer.cpp
  rigid_body.cpp
  surface_moments.cpp
  iterative_mobility.cpp
  uniform_pressure.cpp)
# Highway (Debian's libhwy-dev) for the explicit-SIMD kernels, dispatched at run time
# (far_field.cpp, near_field.cpp, close_candidates.cpp, polar_rule.cpp); no fast-math flag anywhere.
find_package(hwy REQUIRED)
target_link_libraries(capsflow_stokes PUBLIC capsflow_mesh capsflow_options PRIVATE hwy::hwy)
# The backend factory: cpu only here; with CAPSFLOW_ENABLE_CUDA, gpu/CMakeLists.txt adds the cuda
# backend and its factory (gpu/far_field_devices_cuda.cpp) to this library instead.
if(NOT CAPSFLOW_ENABLE_CUDA)
  target_sources(capsflow_stokes PRIVATE far_field_devices_cpu.cpp)
endif()
