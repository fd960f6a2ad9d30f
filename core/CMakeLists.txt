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
  controller.cpp
  input_error.cpp
  landing.cpp
  landing_lane.cpp
  landing_metrics.cpp
  lqr.cpp
  parameter_table.cpp
  plant.cpp
  scenario.cpp
  sizing.cpp
  stop_distance_bound.cpp
  toml_depth.cpp
  trace.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp)
add_library(isbs::core ALIAS isbs_core)
target_include_directories(isbs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isbs_core PUBLIC Eigen3::Eigen isbs_compile_options PRIVATE tomlplusplus::tomlplusplus)
