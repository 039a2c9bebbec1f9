# vantage_objects: generating and importing the object database (mesh tools, stable poses,
# grasps, symmetry, the generated classes, the importer, previews). Offline tooling, not
# simulation: only the `objects` and `perceive` commands and their tests use it.
file(GLOB objects_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
file(GLOB objects_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")

add_library(vantage_objects ${objects_sources} ${objects_headers})
target_include_directories(vantage_objects PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vantage_objects PUBLIC vantage_sim)
vantage_strict(vantage_objects)
# The checkout, for the default class catalog assets/classes/kitchen.yaml ($VANTAGE_CLASS_CATALOG
# overrides it).
target_compile_definitions(vantage_objects PRIVATE VANTAGE_OBJECTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
