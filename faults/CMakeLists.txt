# isbs::faults — the fault catalogue, runway conditions, redundancy configurations
# and the monitor: what breaks and how it changes the plant.
add_library(isbs_faults
  configurations.cpp
  fault_catalogue.cpp
  fault_injector.cpp
  fault_spec.cpp
  run.cpp
  run_options.cpp
  runway_conditions.cpp
  supply_monitor.cpp)
add_library(isbs::faults ALIAS isbs_faults)
target_include_directories(isbs_faults PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/isbs>)
target_link_libraries(isbs_faults PUBLIC isbs::core $<BUILD_INTERFACE:isbs_compile_options>)
