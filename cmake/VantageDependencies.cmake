# Every third-party dependency, found once, exposed as a target whose include directories are
# SYSTEM (so our strict warnings do not fire on their headers). All come from Debian packages
# that tools/setup.sh installs.

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# --- planner side: PCL and Eigen (plus the file formats the planner reads) -------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The planner uses PCL's point types and PCD I/O only (its searches, features and registration
# are its own): vantage_pcl links pcl_common and pcl_io. PCL's features are found for one test
# that cross-checks the FPFH pair features against PCL's (vantage_pcl_features).
find_package(PCL 1.12 REQUIRED COMPONENTS common io features)
add_library(vantage_pcl INTERFACE)
target_include_directories(vantage_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(vantage_pcl INTERFACE ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES}
                                            Eigen3::Eigen)
add_library(vantage_pcl_features INTERFACE)
target_link_libraries(vantage_pcl_features INTERFACE vantage_pcl ${PCL_FEATURES_LIBRARIES})
# PCL_DEFINITIONS carries flags such as -march=...; we keep only the -D definitions so that
# alignment and instruction set match Debian's baseline x86-64 build of PCL.
foreach(def IN LISTS PCL_DEFINITIONS)
  if(def MATCHES "^-D")
    string(REGEX REPLACE "^-D" "" def "${def}")
    target_compile_definitions(vantage_pcl INTERFACE ${def})
  endif()
endforeach()

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# --- sim side: Bullet, urdfdom, assimp, OSMesa, libpng ---------------------------------------
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(urdfdom REQUIRED)
pkg_check_modules(URDFDOM_PC QUIET urdfdom)  # only for its version: the CMake config has none
find_package(assimp REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

# --- tools and tests ---------------------------------------------------------------------------
find_package(CLI11 REQUIRED)
if(VANTAGE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()

# --- the Python package (python/) and Python policies in the `vantage` program ---------------
# Debian's interpreter (/usr/bin/python3), whatever python3 comes first on PATH: its pybind11,
# numpy and pytest are the ones tools/setup.sh installs.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 2.6 REQUIRED CONFIG)
