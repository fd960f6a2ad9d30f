# Google Benchmark programs; bench/README.md holds the measured numbers.
add_executable(isbs_bench_landing bench_landing.cpp)
target_link_libraries(isbs_bench_landing PRIVATE isbs::core isbs_compile_options benchmark::benchmark)

add_executable(isbs_bench_campaign bench_campaign.cpp)
target_link_libraries(isbs_bench_campaign PRIVATE isbs::campaigns isbs_compile_options benchmark::benchmark)
target_compile_definitions(isbs_bench_campaign PRIVATE ISBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
