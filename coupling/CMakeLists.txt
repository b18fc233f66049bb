# The coupling layer (issue: coupling). Empty until its sources land; joins dem/ and fem/.
add_library(brash_coupling INTERFACE)
target_include_directories(brash_coupling INTERFACE include)
target_link_libraries(brash_coupling INTERFACE brash_dem brash_fem)
