# The shell FEM module: knows nothing of dem/ or of files, except meshes read and made through gmsh.
add_library(brash_fem
  src/gmsh_mesh.cpp
  src/msh_check.cpp
  src/modal_solver.cpp
  src/shell_model.cpp
  src/transient.cpp
  src/shell_element.cpp
)
target_include_directories(brash_fem PUBLIC include ${SPECTRA_INCLUDE_DIR})
target_link_libraries(brash_fem PUBLIC Eigen3::Eigen CHOLMOD::CHOLMOD Gmsh::Gmsh)
brash_target_defaults(brash_fem)
