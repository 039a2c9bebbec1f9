# vantage_sim: physics world, robot model, laser, renderer, episodes and the campaign suites.
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
file(GLOB_RECURSE sim_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
# Object-database generation and import (sim/objects) is offline tooling, a library of its own
# that only the `objects` and `perceive` commands use (sim/objects/CMakeLists.txt).
list(FILTER sim_sources EXCLUDE REGEX "/sim/objects/")
list(FILTER sim_headers EXCLUDE REGEX "/sim/objects/")

# vantage_campaign: the campaign runner, results, summaries and Slurm arrays (sim/campaign/). It
# includes no other sim module and no planner header (it runs `vantage episode` and reads what
# that writes): it builds on common/ alone, so its tests (and the CI's sanitizer run of them)
# build without physics or PCL.
file(GLOB campaign_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/campaign/*.cc")
file(GLOB campaign_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/campaign/*.h")
# The suites check scene files and visible bands against the world: they stay in vantage_sim.
list(REMOVE_ITEM campaign_sources "${CMAKE_CURRENT_SOURCE_DIR}/campaign/suite.cc")
list(REMOVE_ITEM campaign_headers "${CMAKE_CURRENT_SOURCE_DIR}/campaign/suite.h")
list(REMOVE_ITEM sim_sources ${campaign_sources})
list(REMOVE_ITEM sim_headers ${campaign_headers})
add_library(vantage_campaign ${campaign_sources} ${campaign_headers})
target_include_directories(vantage_campaign PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vantage_campaign PUBLIC vantage_common nlohmann_json::nlohmann_json)
# Linked into the Python module (a shared object), and without PCL's targets (whose Qt/VTK
# interface gives -fPIC to the libraries that link them): position-independent by itself.
set_target_properties(vantage_campaign PROPERTIES POSITION_INDEPENDENT_CODE ON)
vantage_strict(vantage_campaign)

add_library(vantage_sim ${sim_sources} ${sim_headers})
target_include_directories(vantage_sim PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(
  vantage_sim
  PUBLIC vantage_planner vantage_campaign PkgConfig::BULLET
  PRIVATE urdfdom::urdfdom_model assimp::assimp PkgConfig::OSMESA PNG::PNG)
target_compile_definitions(vantage_sim PRIVATE VANTAGE_URDFDOM_VERSION="${URDFDOM_PC_VERSION}"
                                               VANTAGE_VERSION_STRING="${PROJECT_VERSION}")
# The checkout, for data defaults such as robots/pr2/pr2.urdf (each overridable by a variable).
target_compile_definitions(vantage_sim PRIVATE VANTAGE_SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vantage_strict(vantage_sim)
add_subdirectory(objects)
