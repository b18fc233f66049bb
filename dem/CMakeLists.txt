add_library(brash_dem
  src/contact_law_registry.cpp
  src/contact_params.cpp
  src/bond.cpp
  src/dem_system.cpp
  src/dem_state.cpp
  src/state_archive.cpp
  src/ice_field.cpp
  src/voronoi_cells.cpp
  src/neighbor_list.cpp
  src/particles.cpp
  src/restitution_map.cpp
  src/restitution_probe.cpp
  src/time_step.cpp
  src/water.cpp
)
target_include_directories(brash_dem PUBLIC include)
target_link_libraries(brash_dem PUBLIC Eigen3::Eigen)
brash_target_defaults(brash_dem)
