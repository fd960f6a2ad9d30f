# isbs::campaigns — campaign files, distributions, counter-based random streams,
# strata, the parallel engine, its record stores (checkpoint, block in memory); and
# isbs::campaigns_mpi, the MPI engine, when Open MPI is found.
find_package(OpenMP REQUIRED)
add_library(isbs_campaigns
  allocation.cpp
  block_records.cpp
  campaign_file.cpp
  campaign_folder.cpp
  campaign_toml.cpp
  checkpoint.cpp
  distribution.cpp
  engine.cpp
  json_text.cpp
  landing_batch.cpp
  latin_hypercube.cpp
  memory_budget.cpp
  metric.cpp
  outcomes.cpp
  output_folder.cpp
  pick_freeze.cpp
  record_codec.cpp
  record_layout.cpp
  record_reader.cpp
  run_record.cpp
  sample_design.cpp
  sampler.cpp
  shard.cpp
  shard_merge.cpp
  sobol_sequence.cpp
  strata.cpp
  subset_campaign.cpp
  subset_simulation.cpp)
add_library(isbs::campaigns ALIAS isbs_campaigns)
target_include_directories(isbs_campaigns PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/isbs>)
target_link_libraries(isbs_campaigns PUBLIC isbs::faults $<BUILD_INTERFACE:isbs_compile_options> tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json
                      PRIVATE OpenMP::OpenMP_CXX)

# The MPI engine (mpirun -np N isbs run ...), built when Open MPI is found; linking it
# defines ISBS_WITH_MPI for its users.
find_package(MPI COMPONENTS CXX QUIET)
option(ISBS_WITH_MPI "Build the MPI distribution of campaigns" ${MPI_CXX_FOUND})
if(ISBS_WITH_MPI)
  add_library(isbs_campaigns_mpi mpi_engine.cpp)
  add_library(isbs::campaigns_mpi ALIAS isbs_campaigns_mpi)
  target_link_libraries(isbs_campaigns_mpi PUBLIC isbs::campaigns MPI::MPI_CXX PRIVATE isbs_compile_options)
  target_compile_definitions(isbs_campaigns_mpi PUBLIC ISBS_WITH_MPI)
endif()
