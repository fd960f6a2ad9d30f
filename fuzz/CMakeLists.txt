# The libFuzzer target (clang only; scripts/fuzz.sh builds and runs it).
add_executable(fuzz_campaign_parser fuzz_campaign_parser.cpp)
target_link_libraries(fuzz_campaign_parser PRIVATE isbs::campaigns isbs_compile_options)
target_link_options(fuzz_campaign_parser PRIVATE -fsanitize=fuzzer)
