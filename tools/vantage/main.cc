// `vantage`: the command-line front end. It parses arguments, calls the libraries and writes
// files; no algorithm lives here.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>

#include "tools/vantage/command.h"

int main(int argc, char** argv) {
  using namespace vantage::tools;
  CLI::App app{
      "vantage: active recognition and grasp selection of partially occluded objects, "
      "run in closed loop against a Bullet world"};
  app.name("vantage");
  app.set_version_flag("--version", "vantage " VANTAGE_VERSION);
  app.require_subcommand(1);

  Action action;
  AddInfoCommand(app, action);
  AddEpisodeCommand(app, action);
  AddReportCommand(app, action);
  AddScanCommand(app, action);
  AddRenderCommand(app, action);
  AddSceneCommand(app, action);
  AddPerceiveCommand(app, action);
  AddObjectsCommand(app, action);
  AddCampaignCommand(app, action);

  // Hidden: the subcommand names, one a line, for tools/run.sh to tell a typo from a command.
  CLI::App* commands = app.add_subcommand("commands", "list the subcommands")->group("");
  commands->callback([&app, &action] {
    action = [&app] {
      for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        if (!sub->get_group().empty()) std::cout << sub->get_name() << "\n";
      }
      return kExitOk;
    };
  });

  std::vector<std::string> args(argv + 1, argv + argc);
  std::reverse(args.begin(), args.end());  // CLI11 takes them reversed
  return ParseAndRun(app, action, std::move(args));
}
