# The test suite: Catch2 v2, each TEST_CASE its own CTest entry.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(isbs_test_main OBJECT main.cpp)
target_link_libraries(isbs_test_main PUBLIC Catch2::Catch2)

add_executable(isbs_tests
  cli_runner.cpp
  test_analytic.cpp
  test_attribution.cpp
  test_campaign_errors.cpp
  test_allocation.cpp
  test_campaigns.cpp
  test_cli_errors.cpp
  test_cli_commands.cpp
  test_controller.cpp
  test_design_campaigns.cpp
  test_designs.cpp
  test_distributions.cpp
  test_elementary.cpp
  test_elementary_exp.cpp
  test_energy_balance.cpp
  test_fault_specs.cpp
  test_fixed_inverse.cpp
  test_foreign_records.cpp
  test_front_doors.cpp
  test_faults.cpp
  test_hydraulics.cpp
  test_integrator.cpp
  test_lanes.cpp
  test_output_values.cpp
  test_paired_difference.cpp
  test_intervals.cpp
  test_parameters.cpp
  test_quantiles.cpp
  test_record_integrity.cpp
  test_redundancy.cpp
  test_reference_scenarios.cpp
  test_report.cpp
  test_risk.cpp
  test_scenarios.cpp
  test_shards.cpp
  test_sobol_indices.cpp
  test_stop_distance_bound.cpp
  test_subset_campaign.cpp
  test_subset_limits.cpp
  test_subset_simulation.cpp
  test_sizing.cpp
  test_output_safety.cpp
  test_svg_plot.cpp
  test_toml_prescan.cpp)
target_link_libraries(isbs_tests PRIVATE isbs_test_main isbs::reports isbs::campaigns isbs::faults isbs::core
                      isbs_compile_options)
target_compile_definitions(isbs_tests PRIVATE
  ISBS_EXECUTABLE="$<TARGET_FILE:isbs>"
  ISBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(isbs_tests isbs)
catch_discover_tests(isbs_tests)

# Counting heap allocations replaces the global operator new: its own executable.
add_executable(isbs_allocation_tests test_no_allocation.cpp)
target_link_libraries(isbs_allocation_tests PRIVATE isbs_test_main isbs::faults isbs::core isbs_compile_options)
catch_discover_tests(isbs_allocation_tests)

# The smoke campaign: fails the build when one of its criteria breaks (exit code 1).
add_test(NAME smoke-campaign
         COMMAND isbs run ${PROJECT_SOURCE_DIR}/campaigns/smoke.toml --out ${CMAKE_CURRENT_BINARY_DIR}/smoke --threads 2)

# The report renders in headless Chromium (Debian chromium, installed by scripts/install-deps.sh).
add_test(NAME report-renders-in-chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_report.sh $<TARGET_FILE:isbs>
                 ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/determinism.toml ${CMAKE_CURRENT_BINARY_DIR}/render)

# MPI: mpirun -np 2 and -np 3 equal one process; interrupt and resume (when built with MPI).
if(ISBS_WITH_MPI)
  add_test(NAME mpi-equals-single-process
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equals_single.sh $<TARGET_FILE:isbs>
                   ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/determinism.toml
                   ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/interruptible.toml ${CMAKE_CURRENT_BINARY_DIR}/mpi)
  add_test(NAME mpi-equals-single-process-runs-allocated-to-a-target
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equals_single.sh $<TARGET_FILE:isbs>
                   ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/target-allocation.toml - ${CMAKE_CURRENT_BINARY_DIR}/mpi-target)
endif()

# fault_trees.xml: a structural check that needs nothing outside the repository (always
# run: well-formed, every gate and basic event defined once, every gate reachable from
# its tree's top, probabilities in [0, 1], each top's rare-event sum equal to the
# summary's failure risk), in stratified and importance-sampling mode; and, as a
# second test on the same outputs, validation against SCRAM's Open-PSA schema. The
# schema is not part of the repository: give it with -DISBS_MEF_SCHEMA=PATH, or it is
# found beside the checkout (../shared/reference, the one optional lookup). Without
# it, or without xmllint, CTest reports the schema test as skipped with the reason.
find_file(ISBS_MEF_SCHEMA open-psa-mef-input.rng
          PATHS ${PROJECT_SOURCE_DIR}/../shared/reference NO_DEFAULT_PATH
          DOC "the Open-PSA MEF RELAX NG schema (SCRAM's share/input.rng); optional")
set(isbs_mef_schema_argument "")
if(ISBS_MEF_SCHEMA)
  set(isbs_mef_schema_argument ${ISBS_MEF_SCHEMA})
else()
  message(STATUS "Open-PSA schema not found: the fault-trees-*-schema tests will be skipped (set ISBS_MEF_SCHEMA)")
endif()
foreach(campaign attribution attribution-importance)
  add_test(NAME fault-trees-${campaign}
           COMMAND bash -c "$<TARGET_FILE:isbs> run ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/${campaign}.toml --out ${CMAKE_CURRENT_BINARY_DIR}/${campaign} --threads 2 > /dev/null && python3 ${CMAKE_CURRENT_SOURCE_DIR}/fault_trees_match_summary.py ${CMAKE_CURRENT_BINARY_DIR}/${campaign}")
  set_tests_properties(fault-trees-${campaign} PROPERTIES FIXTURES_SETUP fault-trees-${campaign}-outputs)
  add_test(NAME fault-trees-${campaign}-schema
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/fault_trees_schema.py ${CMAKE_CURRENT_BINARY_DIR}/${campaign}
                   ${isbs_mef_schema_argument})
  set_tests_properties(fault-trees-${campaign}-schema PROPERTIES FIXTURES_REQUIRED fault-trees-${campaign}-outputs
                                                                 SKIP_RETURN_CODE 77)
endforeach()

# The lane kernels define only their own functions and contain no fused multiply-add.
add_test(NAME lane-kernels-are-self-contained
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_lane_kernels.sh
                 2 $<TARGET_OBJECTS:isbs_lanes_w2> 4 $<TARGET_OBJECTS:isbs_lanes_w4> 8 $<TARGET_OBJECTS:isbs_lanes_w8>)

# The installed package: a project outside isbs builds against it with find_package(isbs).
add_test(NAME installed-package-builds-a-consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_builds.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/consumer)

# Sobol' indices and subset simulation against OpenTURNS 1.20 (Debian python3-openturns;
# the system Python, which has it).
add_executable(uq_crosscheck uq_crosscheck.cpp)
target_link_libraries(uq_crosscheck PRIVATE isbs::reports isbs::campaigns isbs_compile_options)
add_test(NAME sobol-and-subset-match-openturns
         COMMAND bash -c "$<TARGET_FILE:uq_crosscheck> > ${CMAKE_CURRENT_BINARY_DIR}/uq_crosscheck.json && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/openturns_crosscheck.py ${CMAKE_CURRENT_BINARY_DIR}/uq_crosscheck.json")
