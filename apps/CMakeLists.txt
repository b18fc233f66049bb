# The brash program: scene reading, the run driver and output; a library so tests can reach it.
add_library(brash_app STATIC
  src/check_command.cpp
  src/history_statistics.cpp
  src/history_writer.cpp
  src/calibration.cpp
  src/checkpoint.cpp
  src/run_output.cpp
  src/study_command.cpp
  src/study_runs.cpp
  src/study_statistics.cpp
  src/ice_builder.cpp
  src/ice_recycler.cpp
  src/mesh_command.cpp
  src/modal_command.cpp
  src/progress.cpp
  src/run_command.cpp
  src/scene_overrides.cpp
  src/scene_reader.cpp
  src/simulation.cpp
  src/statistics.cpp
  src/stats_command.cpp
  src/structure_builder.cpp
  src/table_reader.cpp
  src/vtk_writer.cpp
)
target_include_directories(brash_app PUBLIC src ${HDF5_INCLUDE_DIRS})
target_link_libraries(brash_app PUBLIC brash_dem brash_fem brash_coupling PkgConfig::TOMLPP ${HDF5_C_LIBRARIES} ${VTK_LIBRARIES})
target_compile_definitions(brash_app PUBLIC ${HDF5_DEFINITIONS})
brash_target_defaults(brash_app)

add_executable(brash src/main.cpp)
target_link_libraries(brash PRIVATE brash_app CLI11::CLI11)
brash_target_defaults(brash)
