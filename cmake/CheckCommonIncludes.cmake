# Fails the build when a common/ source includes a header of the libraries above it: common/ is
# the bottom layer, below both planner/ and sim/ (and it needs no third-party library).
#
# Usage: cmake -DSOURCES="a.cc;b.h" -DSTAMP=file -P CheckCommonIncludes.cmake
set(FORBIDDEN "planner/" "sim/" "tools/" "pcl/" "Eigen/" "bullet/" "btBullet" "yaml-cpp/"
              "nlohmann/")
set(RULE "common/ must include neither planner/ nor sim/ (nor tools/ or a third-party library's "
         "headers)")
string(JOIN "" RULE ${RULE})
include("${CMAKE_CURRENT_LIST_DIR}/CheckIncludes.cmake")
