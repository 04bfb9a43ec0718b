# Google Benchmark programs: run them by hand (they are not ctest tests: tests check correctness, not time).
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE vsing::core benchmark::benchmark_main vsing_warnings)
add_executable(bench_temporal bench_temporal.cpp)
target_link_libraries(bench_temporal PRIVATE vsing::temporal benchmark::benchmark_main vsing_warnings)
add_executable(bench_reconstruct bench_reconstruct.cpp)
target_link_libraries(bench_reconstruct PRIVATE vsing::reconstruct benchmark::benchmark_main vsing_warnings)
add_executable(bench_map bench_map.cpp)
target_link_libraries(bench_map PRIVATE vsing::map benchmark::benchmark_main vsing_warnings)
