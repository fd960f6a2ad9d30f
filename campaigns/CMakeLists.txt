# isbs::campaigns — campaign files, distributions, counter-based random streams,
# strata, the parallel engine and its checkpoint.
find_package(OpenMP REQUIRED)
add_library(isbs_campaigns
  allocation.cpp
  campaign_file.cpp
  campaign_folder.cpp
  campaign_toml.cpp
  checkpoint.cpp
  distribution.cpp
  engine.cpp
  metric.cpp
  outcomes.cpp
  record_layout.cpp
  record_reader.cpp
  run_record.cpp
  sampler.cpp
  shard.cpp
  strata.cpp)
add_library(isbs::campaigns ALIAS isbs_campaigns)
target_include_directories(isbs_campaigns PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/isbs>)
target_link_libraries(isbs_campaigns PUBLIC isbs::faults $<BUILD_INTERFACE:isbs_compile_options> tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json
                      PRIVATE OpenMP::OpenMP_CXX)
