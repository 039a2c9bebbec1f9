// ParseAndRun: the one place that turns a parsed command line into an exit code (main() and the
// campaign's forked episode workers).

#include <cerrno>
#include <iostream>
#include <system_error>

#include "sim/campaign/results.h"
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
  } catch (const std::system_error& e) {
    std::cerr << "vantage: error: " << e.what() << "\n";
    const std::error_category& category = e.code().category();
    const int code = category == std::generic_category() || category == std::system_category()
                         ? e.code().value()
                         : 0;
    const bool environmental = code == ENOSPC || code == EDQUOT || code == EROFS || code == EIO ||
                               sim::IsEnvironmentalMessage(e.what());
    return environmental ? kExitEnvironmental : kExitError;
  } catch (const std::exception& e) {
    std::cerr << "vantage: error: " << e.what() << "\n";
    return sim::IsEnvironmentalMessage(e.what()) ? kExitEnvironmental : kExitError;
  }
}

}  // namespace vantage::tools
