// `vantage info`: the versions of every dependency, proving each one links and runs headless.

#include <iostream>

#include "planner/core/version.h"
#include "sim/core/version.h"
#include "sim/render/gl_context.h"
#include "tools/vantage/command.h"

namespace vantage::tools {

void AddInfoCommand(CLI::App& app, Action& action) {
  CLI::App* info = app.add_subcommand("info", "print the versions of every linked library");
  info->callback([&action] {
    action = [] {
      std::cout << "vantage   " << VANTAGE_VERSION << "\n"
                << "Bullet    " << sim::BulletVersion() << "\n"
                << "PCL       " << planner::PclVersion() << "\n"
                << "Eigen     " << planner::EigenVersion() << "\n"
                << "assimp    " << sim::AssimpVersion() << "\n"
                << "urdfdom   " << sim::UrdfdomVersion() << "\n"
                << "OSMesa    " << sim::ProbeGlRenderer() << "\n";
      return kExitOk;
    };
  });
}

}  // namespace vantage::tools
