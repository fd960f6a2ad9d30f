# isbs::reports — statistics, intervals, the writers of a campaign's outputs and of
# one landing's JSON.
add_library(isbs_reports
  campaign_files.cpp
  campaign_merge.cpp
  campaign_plan.cpp
  campaign_report.cpp
  campaign_rows.cpp
  campaign_run.cpp
  campaign_statistics.cpp
  cut_sets.cpp
  cut_sets_csv.cpp
  fault_tree_xml.cpp
  html_report.cpp
  html_text.cpp
  intervals.cpp
  junit_xml.cpp
  landing_json.cpp
  paired_difference.cpp
  plan_json.cpp
  provenance.cpp
  quantiles.cpp
  risk.cpp
  runs_csv.cpp
  sensitivity_analysis.cpp
  sensitivity_html.cpp
  sobol_indices.cpp
  stopping_rule.cpp
  subset_estimate.cpp
  subset_report.cpp
  subset_statistics.cpp
  svg_axes.cpp
  svg_geometry.cpp
  svg_plot.cpp
  wall_time_estimate.cpp
  summary_json.cpp)
add_library(isbs::reports ALIAS isbs_reports)
target_include_directories(isbs_reports PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/isbs>)
target_link_libraries(isbs_reports PUBLIC isbs::campaigns nlohmann_json::nlohmann_json $<BUILD_INTERFACE:isbs_compile_options>)
