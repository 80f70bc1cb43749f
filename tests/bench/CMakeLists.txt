# Google Benchmarks, one per method, at 10k, 100k and 1M points, each beside
# the PCL or naive equivalent measured in the same run.
find_package(benchmark REQUIRED)
file(GLOB TB_BENCH_SOURCES CONFIGURE_DEPENDS *_bench.cpp)
add_executable(tb_bench ${TB_BENCH_SOURCES})
target_link_libraries(tb_bench PRIVATE tb_harness tb_warnings tb_pcl benchmark::benchmark_main fmt::fmt)
target_include_directories(tb_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)  # tests/support
