add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE brash_dem benchmark::benchmark)
brash_target_defaults(bench_dem)

add_executable(bench_fem bench_fem.cpp)
target_link_libraries(bench_fem PRIVATE brash_fem benchmark::benchmark)
brash_target_defaults(bench_fem)

add_executable(bench_coupling bench_coupling.cpp)
target_link_libraries(bench_coupling PRIVATE brash_coupling benchmark::benchmark)
brash_target_defaults(bench_coupling)

add_executable(bench_ice bench_ice.cpp)
target_link_libraries(bench_ice PRIVATE brash_dem benchmark::benchmark)
brash_target_defaults(bench_ice)
