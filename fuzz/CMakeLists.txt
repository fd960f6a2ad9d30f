# The libFuzzer targets (clang only; scripts/fuzz.sh builds and runs them): the TOML
# pre-scan with toml++, the campaign parser, the record decoder; and the program that
# writes the record decoder's seeds.
foreach(target fuzz_toml_prescan fuzz_campaign_parser fuzz_record_decoder fuzz_record_seeds)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE isbs::campaigns isbs_compile_options)
endforeach()
foreach(target fuzz_toml_prescan fuzz_campaign_parser fuzz_record_decoder)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The record decoder's campaigns are files of the source tree (record_decoder_input.h).
foreach(target fuzz_record_decoder fuzz_record_seeds)
  target_compile_definitions(${target} PRIVATE ISBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
