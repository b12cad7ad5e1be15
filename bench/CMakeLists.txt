find_package(benchmark REQUIRED)
find_path(IMPCTL_BENCH_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(IMPCTL_BENCH_MUJOCO_LIBRARY mujoco REQUIRED)
add_executable(impctl_bench bench_controllers.cpp bench_latency.cpp bench_robot_models.cpp bench_plants.cpp
                            bench_analysis.cpp bench_sweep.cpp)
target_include_directories(impctl_bench SYSTEM PRIVATE ${IMPCTL_BENCH_MUJOCO_INCLUDE_DIR})
target_link_libraries(impctl_bench PRIVATE impctl::core impctl::yaml impctl::robot_files impctl::mujoco
                                           ${IMPCTL_BENCH_MUJOCO_LIBRARY} benchmark::benchmark impctl_warnings)
target_compile_definitions(impctl_bench PRIVATE IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPCTL_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" IMPCTL_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
# each kind of benchmark runs once, briefly, in make test (that it runs, not its figures)
add_test(NAME bench.runs COMMAND impctl_bench --benchmark_min_time=0.001 --benchmark_filter=BM_Cycle/0|BM_PlanarDb|BM_PlanarCompute)
add_test(NAME bench.panda_cycle_runs COMMAND impctl_bench --benchmark_min_time=0.001 --benchmark_filter=BM_CyclePanda/1/1/1|BM_PandaCompute/1)
add_test(NAME bench.robot_models_run COMMAND impctl_bench --benchmark_min_time=0.001 --benchmark_filter=compute/)
add_test(NAME bench.plants_run COMMAND impctl_bench --benchmark_min_time=0.001 --benchmark_filter=BM_PlantStep/|BM_PandaNative|BM_RealTime/0/0/0/0)
add_test(NAME bench.latency_runs COMMAND impctl_bench --benchmark_filter=BM_LatencyPlanar/0)
add_test(NAME bench.analysis_runs COMMAND impctl_bench --benchmark_min_time=0.001 --benchmark_filter=BM_EigenAnalysis1d|BM_Analyze1d)
add_test(NAME bench.sweep_runs COMMAND impctl_bench --benchmark_min_time=0.001 --benchmark_filter=BM_Sweep/2)
