# vantage_planner: perception, belief and action selection. PCL and Eigen only: it must build
# without Bullet, urdfdom, assimp or OSMesa (see cmake/CheckPlannerIncludes.cmake).
file(GLOB_RECURSE planner_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
file(GLOB_RECURSE planner_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")

add_library(vantage_planner ${planner_sources} ${planner_headers})
target_include_directories(vantage_planner PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vantage_planner PUBLIC vantage_common vantage_pcl Eigen3::Eigen yaml-cpp
                                             nlohmann_json::nlohmann_json Threads::Threads)
# The checkout, for the default object database (assets/objects; VANTAGE_OBJECT_DB overrides it).
# On that file alone, so the other objects stay the same for every checkout (a shared ccache).
set_source_files_properties(
  objects/object_database.cc PROPERTIES COMPILE_DEFINITIONS
                                        VANTAGE_PLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vantage_strict(vantage_planner)

set(stamp "${CMAKE_CURRENT_BINARY_DIR}/planner_includes.ok")
add_custom_command(
  OUTPUT "${stamp}"
  COMMAND "${CMAKE_COMMAND}" "-DSOURCES=${planner_sources};${planner_headers}" "-DSTAMP=${stamp}"
          -P "${PROJECT_SOURCE_DIR}/cmake/CheckPlannerIncludes.cmake"
  DEPENDS ${planner_sources} ${planner_headers} "${PROJECT_SOURCE_DIR}/cmake/CheckPlannerIncludes.cmake"
          "${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake"
  COMMENT "Checking that planner/ includes no sim-side headers"
  VERBATIM)
add_custom_target(vantage_planner_include_check DEPENDS "${stamp}")
add_dependencies(vantage_planner vantage_planner_include_check)
