#pragma once
/// @file
/// Versions of the sim-side libraries, read at run time where the library can tell.

#include <string>

namespace vantage::sim {

/// Bullet's version from btGetVersion(), e.g. "3.24", with its scalar precision.
std::string BulletVersion();
/// assimp's run-time version, e.g. "5.2.5".
std::string AssimpVersion();
/// urdfdom's version as found by CMake, plus a run-time check that the parser works.
std::string UrdfdomVersion();

}  // namespace vantage::sim
