// `vantage report DIR`: re-runs a few of the campaign's failures with snapshots
// (sim/campaign/failures.h) and writes DIR/report.html with plots (tools/report.py).

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "sim/campaign/campaign.h"
#include "sim/campaign/failures.h"
#include "tools/vantage/campaign_worker.h"
#include "tools/vantage/command.h"

namespace vantage::tools {

void AddReportCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "report",
      "write DIR/report.html of a campaign directory: plots (tools/report.py) and snapshots of a "
      "few failures, re-run with --snapshots into DIR/failures/");
  struct Args {
    std::string dir;
    int failure_snapshots = 3;
    int threads = 0;
    double timeout_s = 600.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("dir", args->dir, "campaign directory")->required();
  cmd->add_option("--failure-snapshots", args->failure_snapshots,
                  "failing episodes to re-run with snapshots, one per failure kind in turn (0: "
                  "none, keep DIR/failures as it is)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "threads of each re-run episode (default: the usable cores)");
  cmd->add_option("--episode-timeout", args->timeout_s, "seconds before a re-run episode is killed")
      ->capture_default_str();
  cmd->callback([&action, args] {
    action = [args] {
      if (args->failure_snapshots < 0) {
        throw std::runtime_error("--failure-snapshots must be ≥ 0");
      }
      if (args->threads < 0) throw std::runtime_error("--threads must be at least 1");
      if (!(args->timeout_s > 0.0)) throw std::runtime_error("--episode-timeout must be > 0");
      // A report never leaves out lines silently: what --resume would refuse, it refuses.
      const std::filesystem::path results = std::filesystem::path(args->dir) / "results.jsonl";
      const sim::ResultsAudit audit = sim::AuditResults(sim::ReadCampaignSpec(args->dir), results);
      if (!audit.refused.empty()) {
        throw std::runtime_error(sim::DescribeRefusedLines(results, audit.refused) +
                                 "; set the campaign right first (vantage campaign ... --resume "
                                 "--repair)");
      }
      if (args->failure_snapshots > 0) {
        sim::FailureSnapshotOptions o;
        o.max_episodes = args->failure_snapshots;
        const std::string worker = WorkerOverride();
        o.episode_command = worker.empty() ? std::vector<std::string>{SelfExe(), "episode"}
                                           : std::vector<std::string>{worker};
        if (worker.empty()) {
          o.in_process = RunEpisodeCommand;
          // As the campaign does: loaded once here, inherited by every forked re-run.
          WarmEpisodeResources(sim::ReadCampaignSpec(args->dir).episode_args);
        }
        o.threads = args->threads > 0 ? args->threads : UsableCores();
        o.episode_timeout_s = args->timeout_s;
        o.log = &std::cout;
        const std::vector<sim::FailureSnapshot> shots = sim::SnapshotFailures(args->dir, o);
        for (const sim::FailureSnapshot& s : shots) {
          std::cout << s.dir << ": " << s.images.size() << " snapshots"
                    << (s.note.empty() ? "" : "; " + s.note) << "\n";
        }
      }
      std::cout.flush();  // our lines before the script's
      return RunPythonTool("report.py", {args->dir});
    };
  });
}

}  // namespace vantage::tools
