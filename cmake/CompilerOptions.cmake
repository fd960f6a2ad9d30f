# Flags shared by every isbs target. Reproducibility first: no FMA contraction,
# no -march=native, no -ffast-math, so results are the same bytes on every x86-64.
add_library(isbs_compile_options INTERFACE)
target_compile_options(isbs_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
  -ffp-contract=off
  $<$<CONFIG:Release>:-O2>)
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "" FORCE)

option(ISBS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ISBS_SANITIZE)
  target_compile_options(isbs_compile_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(isbs_compile_options INTERFACE -fsanitize=address,undefined)
endif()
