#pragma once
// The pieces every subcommand of the `vantage` program shares. A subcommand lives in its own
// file: it registers its options on a CLI11 sub-app and sets the action to run after parsing.
// Actions return the process exit code; bad input is reported by throwing std::exception,
// which main() prints as "vantage: error: ..." with exit code 1.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace vantage::tools {

/// What main() runs once the command line has parsed.
using Action = std::function<int()>;

/// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;  // bad input or a failed run; the message says why
inline constexpr int kExitUsage = 2;  // the command line itself is wrong

void AddInfoCommand(CLI::App& app, Action& action);
void AddEpisodeCommand(CLI::App& app, Action& action);
/// Loads what `vantage episode` with these arguments (its --db, --params, --ablate) shares across
/// the episodes of one process: the database, the PR2, the catalog and the database
/// preparation. A campaign calls it before forking workers so they inherit it.
void WarmEpisodeResources(const std::vector<std::string>& episode_args);
void AddCampaignCommand(CLI::App& app, Action& action);
void AddReportCommand(CLI::App& app, Action& action);

/// Checks a number given on the command line: finite and within lo..hi (lo excluded when
/// `lo_open`). @throws std::invalid_argument "OPTION: V is not finite and within (lo, hi]".
/// CLI11's PositiveNumber and Range compare, so NaN passed them (and inf passed PositiveNumber).
void CheckOptionRange(const std::string& option, double value, double lo, bool lo_open, double hi);

/// Parses `args` (the command line without the program name, reversed, as CLI11 takes them) and
/// runs the action it set: the exit code, with a ParseError printed by CLI11 (exit 2, or 0 for
/// --help) and a thrown exception as "vantage: error: ..." (exit 1).
int ParseAndRun(CLI::App& app, const Action& action, std::vector<std::string> args);

/// Runs tools/SCRIPT with /usr/bin/python3 and ARGS; @throws std::runtime_error when it fails.
int RunPythonTool(const std::string& script, const std::vector<std::string>& args);
void AddObjectsCommand(CLI::App& app, Action& action);
void AddScanCommand(CLI::App& app, Action& action);
void AddRenderCommand(CLI::App& app, Action& action);
void AddSceneCommand(CLI::App& app, Action& action);
void AddPerceiveCommand(CLI::App& app, Action& action);

}  // namespace vantage::tools
