// ParseAndRun: the one place that turns a parsed command line into an exit code (main() and the
// campaign's forked episode workers).

#include <cerrno>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "python/bridge/python_policy.h"
#include "sim/campaign/results.h"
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
  } catch (const python::PolicyError& e) {
    // Python's traceback first; the one-line error stays the last line (what a campaign keeps).
    std::cerr << e.traceback() << "vantage: error: " << e.what() << "\n";
    return kExitError;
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
