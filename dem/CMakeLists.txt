add_library(brash_dem
  src/contact_batch.cpp
  src/contact_law_registry.cpp
  src/contact_params.cpp
  src/bond.cpp
  src/block_schedule.cpp
  src/bond_batch.cpp
  src/dem_system.cpp
  src/dem_state.cpp
  src/force_passes.cpp
  src/drift.cpp
  src/state_archive.cpp
  src/ice_field.cpp
  src/voronoi_cells.cpp
  src/neighbor_list.cpp
  src/particles.cpp
  src/restitution_map.cpp
  src/restitution_probe.cpp
  src/rigid_body.cpp
  src/rigid_floes.cpp
  src/time_step.cpp
  src/water.cpp
)
target_include_directories(brash_dem PUBLIC include)
target_link_libraries(brash_dem PUBLIC Eigen3::Eigen)
brash_target_defaults(brash_dem)
# The batched kernel's selects (a ? b : c over quotients and roots formed for every lane) become
# SIMD blends only when the compiler may evaluate both sides; no value changes (contact_batch.h, bond_batch.h, drift.h).
set_source_files_properties(src/bond_batch.cpp src/contact_batch.cpp src/drift.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
