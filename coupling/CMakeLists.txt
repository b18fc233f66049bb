# The coupling layer: joins dem/ and fem/ (structure surface, sphere–triangle contact, load transfer,
# structure models, the coupled stepper).
add_library(brash_coupling
  src/coupled_stepper.cpp
  src/sphere_triangle.cpp
  src/structure_model.cpp
  src/structure_contacts.cpp
  src/structure_surface.cpp
  src/waterline.cpp
)
target_include_directories(brash_coupling PUBLIC include)
target_link_libraries(brash_coupling PUBLIC brash_dem brash_fem)
brash_target_defaults(brash_coupling)
