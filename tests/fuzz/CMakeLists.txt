# libFuzzer targets (BRASH_FUZZ=ON, clang): the scene reader and the mesh reader. The libraries are
# built with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt); scripts/fuzz.sh
# builds and runs them.
foreach(target fuzz_scene fuzz_mesh)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE brash_app)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  brash_target_defaults(${target})
endforeach()
