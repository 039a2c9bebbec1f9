# The Python package `vantage` (built into build/python/vantage, importable with
# PYTHONPATH=build/python) and the bridge it shares with the `vantage` program: Python policies
# called from the C++ loop (python/bridge/policy_bridge.h).

add_library(vantage_python_bridge STATIC bridge/policy_bridge.cc bridge/policy_bridge.h
                                         bridge/python_policy.h)
target_include_directories(vantage_python_bridge PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vantage_python_bridge PUBLIC vantage_sim pybind11::pybind11)
# pybind11's types must not be visible outside the module or program that holds them.
set_target_properties(vantage_python_bridge PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                       POSITION_INDEPENDENT_CODE ON)
vantage_strict(vantage_python_bridge)

set(package_dir "${PROJECT_BINARY_DIR}/python/vantage")
# NO_EXTRAS: no LTO (a serial link of every static library) and no strip; the build stays quick.
pybind11_add_module(vantage_python_module MODULE NO_EXTRAS module/module.cc)
set_target_properties(vantage_python_module PROPERTIES OUTPUT_NAME _vantage
                                                       LIBRARY_OUTPUT_DIRECTORY "${package_dir}")
target_link_libraries(vantage_python_module PRIVATE vantage_episode_command vantage_python_bridge)
# The static libraries' symbols stay inside the module (no clash with another copy in-process).
target_link_options(vantage_python_module PRIVATE "LINKER:--exclude-libs,ALL")
vantage_strict(vantage_python_module)

# The package's Python sources, copied next to the module on every build.
file(GLOB package_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vantage/*.py")
set(package_copies "")
foreach(src IN LISTS package_sources)
  get_filename_component(name "${src}" NAME)
  add_custom_command(OUTPUT "${package_dir}/${name}" COMMAND "${CMAKE_COMMAND}" -E copy_if_different
                     "${src}" "${package_dir}/${name}" DEPENDS "${src}")
  list(APPEND package_copies "${package_dir}/${name}")
endforeach()
add_custom_target(vantage_python_sources ALL DEPENDS ${package_copies})
add_dependencies(vantage_python_module vantage_python_sources)
