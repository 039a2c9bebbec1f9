#pragma once
/// @file
/// Python policies by name, for C++ callers that never touch Python themselves (the `vantage`
/// program): `--policy py:FILE.py:CLASS` names a class of a Python file whose instances choose
/// the views (python/bridge/policy_bridge.h says what they see and must return). The interpreter
/// is embedded and started on first use; nothing here needs the caller to hold the GIL.

#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/scan.h"
#include "planner/decision/policy.h"

namespace vantage::python {

/// A policy named `py:FILE.py:CLASS`.
struct PolicySpec {
  std::string text;  ///< as given
  std::filesystem::path file;
  std::string class_name;
};

/// Whether `policy` names a Python policy (starts with "py:").
bool IsPythonPolicySpec(std::string_view policy);

/// Parses `py:FILE.py:CLASS` (FILE may hold ':' and '/'; CLASS is a Python identifier).
/// @throws std::runtime_error naming the text and what is wrong with it.
PolicySpec ParsePolicySpec(const std::string& text);

/// Raised through the loop when a Python policy fails: `what()` is one line (the policy, the
/// step, the error); `traceback()` is Python's traceback when Python raised, else empty.
class PolicyError : public std::runtime_error {
 public:
  PolicyError(const std::string& message, std::string traceback)
      : std::runtime_error(message), traceback_(std::move(traceback)) {}
  const std::string& traceback() const { return traceback_; }

 private:
  std::string traceback_;
};

/// What a policy sees beyond planner::PolicyContext, read from the episode while it chooses.
/// Pointers may be null (then the state's fields are empty).
struct PolicyExtras {
  const std::vector<planner::Hypothesis>* belief = nullptr;  ///< after this step's update
  const planner::Scan* scan = nullptr;                       ///< the latest scan
  double utility = 0.0;                                      ///< f after this step's update
};

/// Makes one episode's policy (each call a fresh one); `extras` gives it, at each choice, what
/// the episode knows beyond the PolicyContext.
using PolicyFactory =
    std::function<std::unique_ptr<planner::Policy>(std::function<PolicyExtras()> extras)>;

/// Loads the class `text` names (starting the embedded interpreter when the process has none)
/// and constructs one instance now, so that a missing file or class, an import that raises or a
/// class without choose() fails before any episode starts. The factory hands out that instance
/// first, then constructs new ones.
/// @throws std::runtime_error (PolicyError when Python raised) naming the file and the class.
PolicyFactory LoadPythonPolicy(const std::string& text);

/// The name the policy `text` reports (its instance's `name`, else the class name), checked as
/// LoadPythonPolicy checks it, in a forked child process, so that this process stays free of an
/// interpreter and of any thread the policy's imports start (a campaign forks workers after).
/// @throws std::runtime_error with the child's message (and traceback lines before it).
std::string CheckPythonPolicy(const std::string& text);

/// Flushes Python's sys.stdout and sys.stderr when an interpreter runs (a forked worker exits
/// without finalising it).
void FlushPythonOutput();

}  // namespace vantage::python
