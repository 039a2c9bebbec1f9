# vantage_sim: physics world, robot model, laser, renderer and episodes. Campaigns are a
# library of their own (sim/campaign/CMakeLists.txt): they include no other sim module.
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
file(GLOB_RECURSE sim_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
# Object-database generation and import (sim/objects) is offline tooling, a library of its own
# that only the `objects` and `perceive` commands use (sim/objects/CMakeLists.txt).
list(FILTER sim_sources EXCLUDE REGEX "/sim/(campaign|objects)/")
list(FILTER sim_headers EXCLUDE REGEX "/sim/(campaign|objects)/")
add_subdirectory(campaign)

add_library(vantage_sim ${sim_sources} ${sim_headers})
target_include_directories(vantage_sim PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(
  vantage_sim
  PUBLIC vantage_planner PkgConfig::BULLET
  PRIVATE urdfdom::urdfdom_model assimp::assimp PkgConfig::OSMESA PNG::PNG)
target_compile_definitions(vantage_sim PRIVATE VANTAGE_URDFDOM_VERSION="${URDFDOM_PC_VERSION}"
                                               VANTAGE_VERSION_STRING="${PROJECT_VERSION}")
# The checkout, for data defaults such as robots/pr2/pr2.urdf (each overridable by a variable).
target_compile_definitions(vantage_sim PRIVATE VANTAGE_SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vantage_strict(vantage_sim)
add_subdirectory(objects)
