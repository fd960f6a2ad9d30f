# isbs::core — one landing: parameters, scenarios, plant, controller, integrator.

# Compile the shipped scenario files into the library.
file(GLOB ISBS_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.toml)
set(ISBS_BUILTIN_SCENARIO_ENTRIES "")
foreach(file IN LISTS ISBS_SCENARIO_FILES)
  get_filename_component(name ${file} NAME_WE)
  file(READ ${file} text)
  string(APPEND ISBS_BUILTIN_SCENARIO_ENTRIES "        {\"${name}\", R\"isbs_toml(${text})isbs_toml\"},\n")
endforeach()
configure_file(builtin_scenarios.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp @ONLY)

add_library(isbs_core
  atomic_file.cpp
  batch_landing.cpp
  controller.cpp
  descriptor_buffer.cpp
  input_error.cpp
  landing.cpp
  landing_lane.cpp
  landing_metrics.cpp
  lqr.cpp
  new_file.cpp
  parameter_table.cpp
  plant.cpp
  scenario.cpp
  sizing.cpp
  stop_distance_bound.cpp
  text.cpp
  toml_depth.cpp
  toml_input.cpp
  toml_strings.cpp
  trace.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp)
add_library(isbs::core ALIAS isbs_core)
target_include_directories(isbs_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/isbs>)
target_link_libraries(isbs_core PUBLIC Eigen3::Eigen $<BUILD_INTERFACE:isbs_compile_options> PRIVATE tomlplusplus::tomlplusplus)
# What a consumer of the installed package needs to compile the headers' templates alike.
target_compile_features(isbs_core PUBLIC cxx_std_20)
target_compile_options(isbs_core INTERFACE $<INSTALL_INTERFACE:-ffp-contract=off>)

# The lane kernels (lane_kernel.cpp), one object library per SIMD width, each compiled
# with its instruction set and reached only through the runtime check of batch_landing.cpp.
# (-mfma only because Eigen's headers demand it next to -mavx512f; -ffp-contract=off keeps
# every a·b + c two roundings, and tests/check_lane_kernels.sh finds no fused instruction.)
foreach(width_flags IN ITEMS "2;" "4;-mavx2" "8;-mavx512f;-mavx512dq;-mfma")
  list(POP_FRONT width_flags width)
  add_library(isbs_lanes_w${width} OBJECT lane_kernel.cpp)
  target_compile_definitions(isbs_lanes_w${width} PRIVATE ISBS_LANE_WIDTH=${width})
  target_compile_options(isbs_lanes_w${width} PRIVATE ${width_flags})
  target_include_directories(isbs_lanes_w${width} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(isbs_lanes_w${width} PRIVATE Eigen3::Eigen isbs_compile_options)
  set_target_properties(isbs_lanes_w${width} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_sources(isbs_core PRIVATE $<TARGET_OBJECTS:isbs_lanes_w${width}>)
endforeach()
