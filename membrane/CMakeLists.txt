add_library(capsflow_membrane
  constitutive_law.cpp
  in_plane_elasticity.cpp
  helfrich_bending.cpp
  tether_layout.cpp
  tether_springs.cpp
  membrane_mechanics.cpp
  dual_areas.cpp
  band_weights.cpp)
target_link_libraries(capsflow_membrane PUBLIC capsflow_mesh capsflow_options)
