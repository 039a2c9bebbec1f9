# `vantage episode` itself, shared with the Python package (python/): the same options give the
# same episode, from the command line or from Python.
add_library(vantage_episode_command STATIC vantage/episode.cc vantage/episode_args.h
                                           vantage/python_tool.cc vantage/run_command.cc)
target_link_libraries(vantage_episode_command PUBLIC vantage_sim vantage_python_bridge CLI11::CLI11)
target_compile_definitions(vantage_episode_command PRIVATE VANTAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(vantage_episode_command PROPERTIES POSITION_INDEPENDENT_CODE ON)
vantage_strict(vantage_episode_command)

# The `vantage` program: one executable, one file per subcommand. It embeds Python for
# `--policy py:FILE.py:CLASS` (started only when such a policy is used).
file(GLOB vantage_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vantage/*.cc")
list(REMOVE_ITEM vantage_cli_sources "${CMAKE_CURRENT_SOURCE_DIR}/vantage/episode.cc"
     "${CMAKE_CURRENT_SOURCE_DIR}/vantage/python_tool.cc"
     "${CMAKE_CURRENT_SOURCE_DIR}/vantage/run_command.cc")
add_executable(vantage ${vantage_cli_sources})
# The `objects` and `perceive` commands are the ones that use vantage_objects.
target_link_libraries(vantage PRIVATE vantage_episode_command vantage_sim vantage_objects
                                      vantage_campaign vantage_planner vantage_python_bridge
                                      pybind11::embed CLI11::CLI11)
target_compile_definitions(vantage PRIVATE VANTAGE_VERSION="${PROJECT_VERSION}"
                                          VANTAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vantage_strict(vantage)
