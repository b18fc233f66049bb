# The brash program, in the folders that show it (docs/design/ARCHITECTURE.md "The program"):
#   cli/       the command line: one file per command, progress
#   scene/     the scene file: schema, reader, --set overrides
#   setup/     from a scene to a ready simulation: ice, structure, coupling, time step
#   output/    what a run writes: history.h5, checkpoints, VTK, summary.json
#   analysis/  statistics of histories and studies
# Headers are include/brash/app/<folder>/; a library so tests can reach it.

# The one HDF5 layer (history, checkpoints, modes, statistics, tests): HDF5 and nothing else.
add_library(brash_h5 STATIC src/output/h5.cpp)
target_include_directories(brash_h5 PUBLIC include ${HDF5_INCLUDE_DIRS})
target_link_libraries(brash_h5 PUBLIC ${HDF5_C_LIBRARIES})
target_compile_definitions(brash_h5 PUBLIC ${HDF5_DEFINITIONS})
brash_target_defaults(brash_h5)

add_library(brash_app STATIC
  src/analysis/history_statistics.cpp
  src/analysis/statistics.cpp
  src/analysis/study_runs.cpp
  src/analysis/study_statistics.cpp
  src/cli/check_command.cpp
  src/cli/mesh_command.cpp
  src/cli/modal_command.cpp
  src/cli/progress.cpp
  src/cli/ranks.cpp
  src/cli/run_command.cpp
  src/cli/run_loop.cpp
  src/cli/run_session.cpp
  src/cli/stats_command.cpp
  src/cli/study_command.cpp
  src/cli/version.cpp
  src/cli/view_command.cpp
  src/output/checkpoint.cpp
  src/output/history_sections.cpp
  src/output/history_writer.cpp
  src/output/run_output.cpp
  src/output/summary.cpp
  src/output/vtk_frames.cpp
  src/output/vtk_writer.cpp
  src/scene/scene_overrides.cpp
  src/scene/scene_reader.cpp
  src/scene/schema.cpp
  src/scene/table_reader.cpp
  src/setup/calibration.cpp
  src/setup/ice_builder.cpp
  src/setup/ice_recycler.cpp
  src/setup/simulation.cpp
  src/setup/structure_builder.cpp
)
target_include_directories(brash_app PUBLIC include)
set_source_files_properties(src/cli/version.cpp PROPERTIES COMPILE_DEFINITIONS BRASH_VERSION="${PROJECT_VERSION}")
target_link_libraries(brash_app PUBLIC brash_dem brash_fem brash_coupling brash_h5 PkgConfig::TOMLPP
                      nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
brash_target_defaults(brash_app)
if(BRASH_HAVE_MPI)
  # MPI stays inside ranks.cpp: the rest of the program knows ranks only through cli/ranks.h.
  set_property(SOURCE src/cli/ranks.cpp APPEND PROPERTY COMPILE_DEFINITIONS BRASH_HAVE_MPI)
  target_link_libraries(brash_app PRIVATE MPI::MPI_CXX)
endif()

add_executable(brash src/cli/main.cpp)
target_link_libraries(brash PRIVATE brash_app CLI11::CLI11)
brash_target_defaults(brash)
