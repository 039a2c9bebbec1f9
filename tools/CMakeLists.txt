# The `vantage` program: one executable, one file per subcommand.
file(GLOB vantage_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vantage/*.cc")
add_executable(vantage ${vantage_cli_sources})
# One program: the `objects` and `perceive` commands are the ones that use vantage_objects.
target_link_libraries(vantage PRIVATE vantage_sim vantage_objects vantage_campaign vantage_planner
                                      CLI11::CLI11)
target_compile_definitions(vantage PRIVATE VANTAGE_VERSION="${PROJECT_VERSION}"
                                          VANTAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vantage_strict(vantage)
