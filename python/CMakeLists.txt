# The Python module `isbs` (pybind11, python/README.md): the package is assembled in
# build/python/isbs/ — the extension _isbs beside the package's .py files — so that
# PYTHONPATH=build/python imports it; `cmake --install` puts it in
# PREFIX/lib/python3/dist-packages/isbs, where Debian's python3 looks for /usr/local.
find_package(OpenMP REQUIRED)
set(isbs_package_dir ${CMAKE_CURRENT_BINARY_DIR}/isbs)

pybind11_add_module(isbs_python MODULE
  arguments.cpp
  campaign.cpp
  catalogues.cpp
  interrupt.cpp
  json_object.cpp
  many_landings.cpp
  module.cpp
  result_memory.cpp
  run_arguments.cpp
  simulate.cpp
  simulate_many.cpp
  threads.cpp
  trace_columns.cpp)
set_target_properties(isbs_python PROPERTIES OUTPUT_NAME _isbs LIBRARY_OUTPUT_DIRECTORY ${isbs_package_dir})
isbs_version_header(isbs_python_version ${PROJECT_SOURCE_DIR}/cli/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h)
add_dependencies(isbs_python isbs_python_version)
target_include_directories(isbs_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(isbs_python PRIVATE isbs::reports isbs::campaigns isbs::faults isbs::core isbs_compile_options
                      nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
# The libraries' symbols stay inside the module.
target_link_options(isbs_python PRIVATE -Wl,--exclude-libs,ALL)

file(GLOB isbs_package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/isbs/*.py)
foreach(source IN LISTS isbs_package_sources)
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${isbs_package_dir}/${name} COPYONLY)
endforeach()

set(ISBS_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "where `cmake --install` puts the package isbs, relative to the prefix")
install(TARGETS isbs_python LIBRARY DESTINATION ${ISBS_PYTHON_INSTALL_DIR}/isbs)
install(FILES ${isbs_package_sources} DESTINATION ${ISBS_PYTHON_INSTALL_DIR}/isbs)

# pytest (Debian's python3-pytest) on the built package, one CTest entry per test file;
# the tests compare with the isbs executable and run the examples.
if(ISBS_BUILD_TESTS)
  file(GLOB isbs_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test IN LISTS isbs_python_tests)
    get_filename_component(name ${test} NAME_WE)
    string(REPLACE "_" "-" name ${name})
    add_test(NAME python-${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python-${name} PROPERTIES ENVIRONMENT
                         "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;ISBS_EXECUTABLE=$<TARGET_FILE:isbs>;ISBS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
