# Benchmarks: built in every build so they cannot rot, run by `make bench` (never by ctest).
add_executable(bench_bem bench_bem.cc)
flapfarm_target_defaults(bench_bem)
target_link_libraries(bench_bem PRIVATE flapfarm::hydro benchmark::benchmark)

add_executable(bench_green_finite_depth bench_green_finite_depth.cc)
flapfarm_target_defaults(bench_green_finite_depth)
target_link_libraries(bench_green_finite_depth PRIVATE flapfarm::hydro benchmark::benchmark)
add_executable(bench_sweep bench_sweep.cc)
flapfarm_target_defaults(bench_sweep)
target_link_libraries(bench_sweep PRIVATE flapfarm::hydro)
target_compile_definitions(bench_bem PRIVATE FLAPFARM_TEST_DATA_DIR="${FLAPFARM_TEST_DATA_DIR}")

add_executable(bench_floating bench_floating.cc)
flapfarm_target_defaults(bench_floating)
target_link_libraries(bench_floating PRIVATE flapfarm::opt benchmark::benchmark)
target_compile_definitions(bench_floating PRIVATE FLAPFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_interaction bench_interaction.cc)
flapfarm_target_defaults(bench_interaction)
target_link_libraries(bench_interaction PRIVATE flapfarm::hydro Ceres::ceres benchmark::benchmark)
target_compile_definitions(bench_interaction PRIVATE FLAPFARM_TEST_DATA_DIR="${FLAPFARM_TEST_DATA_DIR}")
