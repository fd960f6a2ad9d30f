# Google Benchmark programs; bench/README.md holds the measured numbers.
add_executable(isbs_bench_landing bench_landing.cpp)
target_link_libraries(isbs_bench_landing PRIVATE isbs::core isbs_compile_options benchmark::benchmark)
