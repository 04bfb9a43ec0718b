# Google Benchmark programs: run them by hand (they are not ctest tests: tests check correctness, not time).
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE vsing::core benchmark::benchmark_main vsing_warnings)
add_executable(bench_servo bench_servo.cpp)
target_link_libraries(bench_servo PRIVATE vsing::servo benchmark::benchmark_main vsing_warnings)
add_executable(bench_validate bench_validate.cpp)
target_link_libraries(bench_validate PRIVATE vsing::validate benchmark::benchmark_main vsing_warnings)
