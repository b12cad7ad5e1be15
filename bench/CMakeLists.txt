find_package(benchmark REQUIRED)
add_executable(impctl_bench bench_controllers.cpp)
target_link_libraries(impctl_bench PRIVATE impctl::core benchmark::benchmark impctl_warnings)
add_test(NAME bench.runs COMMAND impctl_bench --benchmark_min_time=0.001 --benchmark_filter=BM_Cycle/0)
