# Fails the build when a common/ source includes a header of the libraries above it: common/ is
# the bottom layer, below both planner/ and sim/. Of the third-party libraries it may use Eigen
# (the grid's points) and yaml-cpp (the field tables), no other.
#
# Usage: cmake -DSOURCES="a.cc;b.h" -DSTAMP=file -P CheckCommonIncludes.cmake
set(FORBIDDEN
    "planner/" "sim/" "tools/" "python/" "pcl/" "bullet/" "btBullet" "LinearMath/" "urdf"
    "assimp/" "GL/" "osmesa" "png.h" "nlohmann/" "pybind11/")
set(RULE "common/ must include neither planner/ nor sim/ (nor tools/, python/ or a third-party "
         "library's headers other than Eigen's and yaml-cpp's)")
string(JOIN "" RULE ${RULE})
include("${CMAKE_CURRENT_LIST_DIR}/CheckIncludes.cmake")
