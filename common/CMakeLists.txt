# vantage_common: the utilities below both sim and planner (atomic files, seed mixing, the
# parallel-for, invariant checks, the spatial grid, the YAML field tables). The standard library,
# Eigen and yaml-cpp only: it must include neither planner/ nor sim/ (see
# cmake/CheckCommonIncludes.cmake).
file(GLOB common_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
file(GLOB common_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")

add_library(vantage_common ${common_sources} ${common_headers})
target_include_directories(vantage_common PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vantage_common PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads)
# Linked into the Python module (a shared object). The libraries that link PCL get -fPIC from
# its Qt/VTK targets' interface; this one links none of them, so it says so itself.
set_target_properties(vantage_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
vantage_strict(vantage_common)

set(stamp "${CMAKE_CURRENT_BINARY_DIR}/common_includes.ok")
add_custom_command(
  OUTPUT "${stamp}"
  COMMAND "${CMAKE_COMMAND}" "-DSOURCES=${common_sources};${common_headers}" "-DSTAMP=${stamp}"
          -P "${PROJECT_SOURCE_DIR}/cmake/CheckCommonIncludes.cmake"
  DEPENDS ${common_sources} ${common_headers} "${PROJECT_SOURCE_DIR}/cmake/CheckCommonIncludes.cmake"
          "${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake"
  COMMENT "Checking that common/ includes neither planner/ nor sim/"
  VERBATIM)
add_custom_target(vantage_common_include_check DEPENDS "${stamp}")
add_dependencies(vantage_common vantage_common_include_check)
