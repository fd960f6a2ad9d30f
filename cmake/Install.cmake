# `cmake --install`: the isbs executable, the four libraries with their headers
# (include/isbs/), and a CMake package so that another project can
#   find_package(isbs)  and link  isbs::core, isbs::faults, isbs::campaigns, isbs::reports.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(isbs_floors core faults campaigns reports)
foreach(floor IN LISTS isbs_floors)
  set_target_properties(isbs_${floor} PROPERTIES EXPORT_NAME ${floor})
  file(GLOB floor_headers ${PROJECT_SOURCE_DIR}/${floor}/*.h)
  list(REMOVE_ITEM floor_headers ${PROJECT_SOURCE_DIR}/campaigns/mpi_engine.h)  # the executable's own, not installed
  install(FILES ${floor_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/isbs)
endforeach()
install(TARGETS isbs_core isbs_faults isbs_campaigns isbs_reports EXPORT isbsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/isbs)
install(TARGETS isbs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT isbsTargets NAMESPACE isbs:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/isbs)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/isbsConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/isbsConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/isbs)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/isbsConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/isbsConfig.cmake ${PROJECT_BINARY_DIR}/isbsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/isbs)
