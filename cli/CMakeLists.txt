# The isbs executable: argument parsing, exit codes, terminal output.
find_package(OpenMP REQUIRED)
isbs_version_header(isbs_version ${CMAKE_CURRENT_SOURCE_DIR}/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h)

add_executable(isbs
  main.cpp
  campaign_summary.cpp
  command_merge.cpp
  command_plan.cpp
  command_bench.cpp
  command_catalogues.cpp
  command_params.cpp
  command_replay.cpp
  command_report.cpp
  command_options.cpp
  command_run.cpp
  command_simulate.cpp
  command_size.cpp
  interrupt_handlers.cpp
  progress.cpp
  scenario_options.cpp)
target_include_directories(isbs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(isbs isbs_version)
target_link_libraries(isbs PRIVATE isbs::reports isbs::campaigns isbs::faults isbs::core isbs_compile_options CLI11::CLI11 nlohmann_json::nlohmann_json
                      OpenMP::OpenMP_CXX)

if(TARGET isbs::campaigns_mpi)
  target_link_libraries(isbs PRIVATE isbs::campaigns_mpi)
endif()
