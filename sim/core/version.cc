#include "sim/core/version.h"

#include <LinearMath/btScalar.h>
#include <assimp/version.h>
#include <urdf_parser/urdf_parser.h>

#include <stdexcept>

namespace vantage::sim {

std::string BulletVersion() {
  const int v = btGetVersion();
  std::string precision = sizeof(btScalar) == sizeof(double) ? "double" : "single";
  return std::to_string(v / 100) + "." + std::to_string(v % 100) + " (" + precision + " precision)";
}

std::string AssimpVersion() {
  return std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor()) + "." +
         std::to_string(aiGetVersionPatch());
}

std::string UrdfdomVersion() {
  // Parse a one-link model so that "info" proves the library links and runs, not just that
  // its headers were found.
  const auto model = urdf::parseURDF(R"(<robot name="probe"><link name="base"/></robot>)");
  if (!model || model->links_.size() != 1) {
    throw std::runtime_error("urdfdom failed to parse a one-link probe model");
  }
  return VANTAGE_URDFDOM_VERSION;
}

}  // namespace vantage::sim
