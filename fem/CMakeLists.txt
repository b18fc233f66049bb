# The shell FEM module (issue: shell FEM). Empty until its sources land; it depends on nothing of dem/.
add_library(brash_fem INTERFACE)
target_include_directories(brash_fem INTERFACE include)
target_link_libraries(brash_fem INTERFACE Eigen3::Eigen)
