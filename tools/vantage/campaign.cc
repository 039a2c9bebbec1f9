// `vantage campaign`: many randomized episodes in worker processes (sim/campaign/campaign.h),
// and `vantage campaign merge` to join shard directories.

#include <unistd.h>

#include <iostream>
#include <sstream>

#include "planner/decision/policy.h"
#include "sim/campaign/campaign.h"
#include "tools/vantage/command.h"

namespace vantage::tools {
namespace {

std::vector<std::string> SplitPolicies(const std::string& text) {
  std::vector<std::string> policies;
  std::stringstream s(text);
  std::string item;
  const std::vector<std::string> known = planner::PolicyNames();
  while (std::getline(s, item, ',')) {
    if (std::find(known.begin(), known.end(), item) == known.end()) {
      std::string names;
      for (const std::string& n : known) names += (names.empty() ? "" : ", ") + n;
      throw std::runtime_error("--policies: unknown policy '" + item + "' (known: " + names + ")");
    }
    if (std::find(policies.begin(), policies.end(), item) != policies.end()) {
      throw std::runtime_error("--policies: '" + item + "' is listed twice");
    }
    policies.push_back(item);
  }
  if (policies.empty()) throw std::runtime_error("--policies: no policy given");
  return policies;
}

std::string SelfExe() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the vantage executable: " + ec.message());
  return path.string();
}

}  // namespace

void AddCampaignCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "campaign", "run many randomized episodes (seeds × policies) in worker processes");
  struct Args {
    std::string seeds;
    std::string policies = "greedy,bfs";
    std::string objects = "4..10";
    std::string visible;
    int jobs = 0;
    double timeout_s = 600.0;
    std::string out;
    bool resume = false;
    std::string shard = "0/1";
    std::vector<std::string> episode_args;
    std::vector<std::string> merge_dirs;
    std::string merge_out;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--seeds", args->seeds, "seed range A..B (inclusive)");
  cmd->add_option("--policies", args->policies, "comma-separated policies")->capture_default_str();
  cmd->add_option("--objects", args->objects, "object count range per scene")
      ->capture_default_str();
  cmd->add_option("--visible", args->visible, "target visible-fraction band, e.g. 0.2..0.6");
  cmd->add_option("--jobs", args->jobs, "parallel workers (default: the core count)");
  cmd->add_option("--episode-timeout", args->timeout_s, "seconds before a worker is killed")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "campaign directory (default campaigns/seeds-A-B)");
  cmd->add_flag("--resume", args->resume, "continue the campaign in --out");
  cmd->add_option("--shard", args->shard, "run only seeds ≡ i (mod n)")->capture_default_str();
  cmd->add_option("--episode-arg", args->episode_args,
                  "an argument passed to every episode (repeatable), e.g. --episode-arg=--ablate "
                  "--episode-arg=no-priors");

  CLI::App* merge = cmd->add_subcommand("merge", "merge campaign directories (e.g. shards)");
  merge->add_option("dirs", args->merge_dirs, "campaign directories")->required();
  merge->add_option("--out", args->merge_out, "merged campaign directory")->required();
  merge->callback([&action, args] {
    action = [args] {
      std::vector<std::filesystem::path> dirs(args->merge_dirs.begin(), args->merge_dirs.end());
      const int n = sim::MergeCampaigns(dirs, args->merge_out);
      std::cout << "merged " << n << " results into " << args->merge_out << "/results.jsonl\n";
      return kExitOk;
    };
  });

  cmd->callback([&action, args, cmd] {
    if (cmd->got_subcommand("merge")) return;
    action = [args] {
      if (args->seeds.empty()) throw std::runtime_error("--seeds A..B is required");
      sim::CampaignSpec spec;
      spec.seeds = sim::ParseIntRange(args->seeds, "--seeds");
      if (spec.seeds.first < 0) throw std::runtime_error("--seeds: seeds must be ≥ 0");
      spec.policies = SplitPolicies(args->policies);
      spec.objects = sim::ParseIntRange(args->objects, "--objects");
      if (spec.objects.first < 1) throw std::runtime_error("--objects: at least 1 object");
      if (!args->visible.empty()) {
        spec.visible = sim::ParseRealRange(args->visible, "--visible");
        if (spec.visible->lo < 0.0 || spec.visible->hi > 1.0) {
          throw std::runtime_error("--visible: the band must lie within 0..1");
        }
      }
      std::tie(spec.shard_index, spec.shard_count) = sim::ParseShard(args->shard);
      spec.episode_args = args->episode_args;
      sim::RunnerOptions options;
      options.out_dir = args->out.empty() ? std::filesystem::path("campaigns") /
                                                ("seeds-" + std::to_string(spec.seeds.first) + "-" +
                                                 std::to_string(spec.seeds.last))
                                          : std::filesystem::path(args->out);
      options.episode_command = {SelfExe(), "episode"};
      options.jobs = args->jobs > 0
                         ? args->jobs
                         : std::max(1, static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN)));
      if (!(args->timeout_s > 0.0)) throw std::runtime_error("--episode-timeout must be > 0");
      options.episode_timeout_s = args->timeout_s;
      options.resume = args->resume;
      options.progress = &std::cerr;
      options.progress_is_tty = ::isatty(STDERR_FILENO) != 0;
      const sim::CampaignReport report = sim::RunCampaign(spec, options);
      std::cout << "campaign " << options.out_dir.string() << ": " << report.ran << " ran, "
                << report.skipped << " already done, of " << report.planned << " in "
                << report.wall_s << " s\n"
                << "results: " << (options.out_dir / "results.jsonl").string() << "\n"
                << "summary: " << (options.out_dir / "summary.md").string() << "\n";
      return kExitOk;
    };
  });
}

}  // namespace vantage::tools
