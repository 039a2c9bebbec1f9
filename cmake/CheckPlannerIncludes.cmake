# Fails the build when a planner/ source includes a header of the sim-side libraries.
# Bullet's headers are also kept off the planner's include path; urdfdom, assimp and OSMesa
# install into /usr/include, where no include-path trick can hide them, so this scan is what
# enforces the dependency direction for them.
#
# Usage: cmake -DSOURCES="a.cc;b.h" -DSTAMP=file -P CheckPlannerIncludes.cmake
set(FORBIDDEN
    "bullet/" "btBulletDynamicsCommon" "btBulletCollisionCommon" "LinearMath/" "BulletCollision/"
    "BulletDynamics/" "BulletSoftBody/" "Bullet3" "urdf_parser/" "urdf_model/" "urdf_world/"
    "urdf_sensor/" "urdfdom" "assimp/" "GL/" "osmesa" "png.h" "sim/" "tools/")
set(RULE "planner/ must not include sim-side headers (Bullet, urdfdom, assimp, OSMesa, libpng, "
         "sim/, tools/)")
string(JOIN "" RULE ${RULE})
include("${CMAKE_CURRENT_LIST_DIR}/CheckIncludes.cmake")
