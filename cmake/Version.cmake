# The version and git commit that `isbs --version` and report provenance show.
# The commit is read at build time, not at configure time: every build runs
# WriteVersionHeader.cmake, which rewrites version.h only when its text changes
# (a new commit, or the tree becoming dirty or clean), so a rebuild after a commit
# reports that commit.
find_package(Git QUIET)
function(isbs_version_header target input output)
  add_custom_target(${target}
    COMMAND ${CMAKE_COMMAND} -DGIT_EXECUTABLE=${GIT_EXECUTABLE} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
            -DINPUT=${input} -DOUTPUT=${output} -DPROJECT_VERSION=${PROJECT_VERSION}
            -P ${CMAKE_SOURCE_DIR}/cmake/WriteVersionHeader.cmake
    BYPRODUCTS ${output}
    COMMENT "isbs version header (git commit)"
    VERBATIM)
endfunction()
