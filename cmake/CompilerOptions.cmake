# Flags shared by every isbs target. Reproducibility first: no FMA contraction,
# no -march=native, no -ffast-math, so results are the same bytes on every x86-64.
add_library(isbs_compile_options INTERFACE)
target_compile_options(isbs_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
  -ffp-contract=off
  $<$<CONFIG:Release>:-O2>)  # after CMAKE_CXX_FLAGS_RELEASE on the command line: -O2 wins, other flags given stay

option(ISBS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
if(ISBS_SANITIZE)
  # Every finding stops the program (no recovery), float-to-integer overflow included.
  set(isbs_sanitizers -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  target_compile_options(isbs_compile_options INTERFACE ${isbs_sanitizers} -fno-omit-frame-pointer -g)
  target_link_options(isbs_compile_options INTERFACE ${isbs_sanitizers})
endif()

option(ISBS_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)
if(ISBS_FUZZ)
  set(isbs_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  target_compile_options(isbs_compile_options INTERFACE ${isbs_fuzz_flags} -fno-omit-frame-pointer -g)
  target_link_options(isbs_compile_options INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
