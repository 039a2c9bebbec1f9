// ParseAndRun: the one place that turns a parsed command line into an exit code (main() and the
// campaign's forked episode workers).

#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "tools/vantage/command.h"

namespace vantage::tools {

void CheckOptionRange(const std::string& option, double value, double lo, bool lo_open, double hi) {
  if (std::isfinite(value) && value <= hi && (lo_open ? value > lo : value >= lo)) return;
  std::ostringstream message;
  message << option << ": " << value << " is not a finite number in " << (lo_open ? "(" : "[") << lo
          << ", " << hi << "]";
  throw std::invalid_argument(message.str());
}

int ParseAndRun(CLI::App& app, const Action& action, std::vector<std::string> args) {
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  try {
    return action ? action() : kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "vantage: error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace vantage::tools
