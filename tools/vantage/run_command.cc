// ParseAndRun: the one place that turns a parsed command line into an exit code (main() and the
// campaign's forked episode workers).

#include <iostream>

#include "python/bridge/python_policy.h"
#include "tools/vantage/command.h"

namespace vantage::tools {

int ParseAndRun(CLI::App& app, const Action& action, std::vector<std::string> args) {
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  try {
    return action ? action() : kExitUsage;
  } catch (const python::PolicyError& e) {
    // Python's traceback first; the one-line error stays the last line (what a campaign keeps).
    std::cerr << e.traceback() << "vantage: error: " << e.what() << "\n";
    return kExitError;
  } catch (const std::exception& e) {
    std::cerr << "vantage: error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace vantage::tools
