# Fails the build when a planner/ source includes a header of the sim-side libraries.
# Bullet's headers are also kept off the planner's include path; urdfdom, assimp and OSMesa
# install into /usr/include, where no include-path trick can hide them, so this scan is what
# enforces the dependency direction for them.
#
# Usage: cmake -DSOURCES="a.cc;b.h" -DSTAMP=file -P CheckPlannerIncludes.cmake
set(forbidden
    "bullet/" "btBulletDynamicsCommon" "btBulletCollisionCommon" "LinearMath/" "BulletCollision/"
    "BulletDynamics/" "BulletSoftBody/" "Bullet3" "urdf_parser/" "urdf_model/" "urdf_world/"
    "urdf_sensor/" "urdfdom" "assimp/" "GL/" "osmesa" "png.h" "sim/" "tools/")
set(failures "")
foreach(src IN LISTS SOURCES)
  file(STRINGS "${src}" lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    foreach(bad IN LISTS forbidden)
      string(FIND "${line}" "${bad}" at)
      if(NOT at EQUAL -1)
        string(APPEND failures "\n  ${src}: ${line}")
      endif()
    endforeach()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "planner/ must not include sim-side headers (Bullet, urdfdom, assimp, "
                      "OSMesa, libpng, sim/, tools/):${failures}")
endif()
if(STAMP)
  file(WRITE "${STAMP}" "ok\n")
endif()
