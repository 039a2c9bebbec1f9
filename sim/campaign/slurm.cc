#include "sim/campaign/slurm.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/atomic_file.h"
#include "sim/campaign/process.h"

namespace vantage::sim {
namespace {

using Clock = std::chrono::steady_clock;

std::string Trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string RangeText(const IntRange& r) {
  return std::to_string(r.first) + ".." + std::to_string(r.last);
}

std::filesystem::path ArrayJsonPath(const std::filesystem::path& out) {
  return out / "slurm" / "array.json";
}

CampaignSpec ShardSpec(const CampaignSpec& spec, int index, int count) {
  CampaignSpec s = spec;
  s.shard_index = index;
  s.shard_count = count;
  return s;
}

std::string ArrayRanges(const std::vector<int>& indices) {
  // 0,1,2,5,7,8 → "0-2,5,7-8"
  std::ostringstream text;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (i > 0) text << ',';
    text << indices[i];
    if (j > i) text << '-' << indices[j];
    i = j + 1;
  }
  return text.str();
}

}  // namespace

int DefaultArrayTasks(const CampaignSpec& spec) {
  return static_cast<int>(std::max<long long>(1, (spec.seeds.size() + 24) / 25));
}

std::filesystem::path SlurmShardDir(const std::filesystem::path& out_dir, int index) {
  return out_dir / "shards" / ("shard-" + std::to_string(index));
}

std::string ShellQuote(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string SbatchQuote(const std::string& text) {
  std::string q = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\' || c == '#') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string SlurmArrayScript(const CampaignSpec& spec, const SlurmOptions& o,
                             const std::vector<int>& indices) {
  if (o.array_tasks < 1) throw std::runtime_error("--array-tasks must be at least 1");
  if (indices.empty()) throw std::runtime_error("no array task to run");
  if (o.campaign_command.empty()) throw std::runtime_error("no campaign command");
  const std::filesystem::path out = std::filesystem::absolute(o.out_dir);
  auto no_newline = [](const std::string& text, const std::string& what) {
    if (text.find('\n') != std::string::npos) {
      throw std::runtime_error(what + ": '" + text + "' holds a line break");
    }
  };
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# A vantage campaign as a Slurm job array, written by `vantage campaign --slurm`.\n"
    << "# Array task I runs shard I/" << o.array_tasks << " of the campaign in " << out.string()
    << "\n# (many episodes per task, each in its own worker process) into shards/shard-I;\n"
    << "# `vantage campaign merge --out DIR DIR/shards/*` joins the shards afterwards.\n"
    << "# Each task resumes its shard, so a requeued or resubmitted task redoes only what is "
       "missing.\n"
    << "#SBATCH --job-name=vantage-campaign\n"
    << "#SBATCH --array=" << ArrayRanges(indices) << "\n"
    << "#SBATCH --output=" << SbatchQuote((out / "slurm" / "task-%a.log").string()) << "\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --ntasks=1\n";
  no_newline(out.string(), "--out");
  if (!o.partition.empty()) {
    no_newline(o.partition, "--partition");
    if (o.partition.find_first_of(" \t'\"") != std::string::npos) {
      throw std::runtime_error("--partition: '" + o.partition + "' is not a partition name");
    }
    s << "#SBATCH --partition=" << o.partition << "\n";
  }
  if (o.jobs_per_task > 0) s << "#SBATCH --cpus-per-task=" << o.jobs_per_task << "\n";
  for (const std::string& arg : o.sbatch_args) {
    no_newline(arg, "--slurm-arg");
    if (arg.rfind("-", 0) != 0) {
      throw std::runtime_error("--slurm-arg: '" + arg + "' is not an sbatch option (-x or --x=v)");
    }
    s << "#SBATCH " << arg << "\n";
  }
  s << "set -euo pipefail\n";
  if (!o.worker.empty()) {
    s << "export VANTAGE_CAMPAIGN_WORKER=" << ShellQuote(o.worker) << "\n";
  }
  s << "shard=${SLURM_ARRAY_TASK_ID:?this script runs as a Slurm array task}\n";
  if (o.jobs_per_task > 0) {
    s << "jobs=" << o.jobs_per_task << "\n";
  } else {
    s << "jobs=${SLURM_CPUS_PER_TASK:-1}\n";
  }
  s << "echo \"vantage campaign: array task $shard on $(hostname) with $jobs workers\" >&2\n";
  s << "exec";
  for (const std::string& a : o.campaign_command) s << " " << ShellQuote(a);
  s << " \\\n  --seeds " << ShellQuote(RangeText(spec.seeds));
  std::string policies;
  for (const std::string& p : spec.policies) {
    if (!policies.empty()) policies += ",";
    policies += spec.PolicyArgument(p);
  }
  s << " --policies " << ShellQuote(policies);
  if (!spec.suite.empty()) {
    // The suite fixes the scenes (and refuses --objects, --visible, --graspable).
    s << " --suite " << ShellQuote(spec.suite_file.empty() ? spec.suite : spec.suite_file);
  } else {
    s << " --objects " << ShellQuote(RangeText(spec.objects));
    if (spec.visible) {
      s << " --visible " << ShellQuote(Number(spec.visible->lo) + ".." + Number(spec.visible->hi));
    }
    if (spec.graspable) s << " --graspable";
  }
  if (!spec.db.empty()) s << " --db " << ShellQuote(spec.db);
  s << " \\\n  --episode-timeout " << ShellQuote(Number(o.episode_timeout_s))
    << " --progress-every " << ShellQuote(Number(o.progress_every_s)) << " --jobs \"$jobs\"";
  s << " \\\n  --shard \"$shard/" << o.array_tasks << "\" --resume --out "
    << ShellQuote((out / "shards").string() + "/shard-") << "\"$shard\"";
  for (const std::string& a : spec.episode_args) {
    no_newline(a, "--episode-arg");
    s << " \\\n  " << ShellQuote("--episode-arg=" + a);
  }
  s << "\n";
  return s.str();
}

std::vector<ShardStatus> SlurmShardStatus(const CampaignSpec& spec, const SlurmOptions& o) {
  std::vector<ShardStatus> status;
  for (int i = 0; i < o.array_tasks; ++i) {
    ShardStatus st;
    st.index = i;
    const CampaignSpec shard = ShardSpec(spec, i, o.array_tasks);
    st.planned = static_cast<int>(PlanItems(shard).size());
    const std::vector<ResultLine> results =
        ReadResults(SlurmShardDir(o.out_dir, i) / "results.jsonl");
    st.done = st.planned - static_cast<int>(MissingItems(shard, results).size());
    status.push_back(st);
  }
  return status;
}

SlurmPlan PrepareSlurmCampaign(const CampaignSpec& spec, SlurmOptions& o) {
  if (spec.shard_count != 1) {
    throw std::runtime_error("--shard cannot be combined with --slurm (the array shards itself)");
  }
  o.out_dir = std::filesystem::absolute(o.out_dir);
  const std::filesystem::path& out = o.out_dir;
  std::error_code ec;
  if (out.string().find('\n') != std::string::npos) {
    throw std::runtime_error("--out: '" + out.string() + "' holds a line break");
  }
  std::filesystem::create_directories(out / "slurm", ec);
  if (ec || ::access((out / "slurm").c_str(), W_OK) != 0) {
    throw std::runtime_error("cannot write to campaign directory " + out.string() +
                             (ec ? ": " + ec.message() : std::string(": not writable")));
  }
  const std::filesystem::path spec_path = out / "campaign.json";
  int stored_tasks = 0;
  if (std::filesystem::exists(spec_path)) {
    if (!o.resume) {
      throw std::runtime_error(out.string() +
                               " already holds a campaign; pass --resume to continue it or "
                               "choose another --out");
    }
    const std::string diff = spec.FirstDifference(ReadCampaignSpec(out));
    if (!diff.empty()) {
      throw std::runtime_error("--resume: " + out.string() + " was made with other options; " +
                               diff + " (this run vs the stored campaign.json)");
    }
    if (!std::filesystem::exists(ArrayJsonPath(out))) {
      throw std::runtime_error("--resume --slurm: " + out.string() +
                               " holds a local campaign, not a Slurm one (no slurm/array.json); "
                               "resume it without --slurm");
    }
    try {
      // At most as many tasks as a campaign has shards (2^32 + 1 wrapped to 1 as an int).
      stored_tasks = static_cast<int>(
          JsonInteger(nlohmann::json::parse(ReadTextFile(ArrayJsonPath(out))).at("array_tasks"), 1,
                      10'000'000));
    } catch (const std::exception& e) {
      throw std::runtime_error(ArrayJsonPath(out).string() + ": field 'array_tasks': " + e.what());
    }
    if (o.array_tasks == 0) o.array_tasks = stored_tasks;
    if (o.array_tasks != stored_tasks) {
      throw std::runtime_error(
          "--resume: " + out.string() +
          " was made with other options; --array-tasks: " + std::to_string(o.array_tasks) + " vs " +
          std::to_string(stored_tasks) + " (this run vs the stored slurm/array.json)");
    }
  }
  if (o.array_tasks == 0) o.array_tasks = DefaultArrayTasks(spec);
  if (o.array_tasks < 1) throw std::runtime_error("--array-tasks must be at least 1");
  if (o.array_tasks > spec.seeds.size()) {
    throw std::runtime_error("--array-tasks " + std::to_string(o.array_tasks) + " exceeds the " +
                             std::to_string(spec.seeds.size()) +
                             " seeds (a task runs whole seeds; some tasks would have nothing)");
  }

  SlurmPlan plan;
  plan.array_tasks = o.array_tasks;
  plan.fresh = stored_tasks == 0;
  for (const ShardStatus& st : SlurmShardStatus(spec, o)) {
    if (!st.complete()) plan.indices.push_back(st.index);
  }
  // The script first: an option it refuses leaves nothing behind.
  const std::string script = plan.indices.empty() ? "" : SlurmArrayScript(spec, o, plan.indices);
  if (stored_tasks == 0) {
    common::WriteFileAtomically(spec_path, spec.ToJson());
    nlohmann::ordered_json a;
    a["array_tasks"] = o.array_tasks;
    a["job_ids"] = nlohmann::ordered_json::array();
    common::WriteFileAtomically(ArrayJsonPath(out), a.dump(2) + "\n");
  }
  plan.script = out / "slurm" / "campaign.sbatch";
  if (!plan.indices.empty()) {
    common::WriteFileAtomically(plan.script, script);
    std::filesystem::permissions(plan.script, std::filesystem::perms::owner_exec,
                                 std::filesystem::perm_options::add, ec);
  }
  return plan;
}

void UndoSlurmPreparation(const SlurmOptions& o) {
  std::error_code ec;
  for (const std::filesystem::path& file :
       {o.out_dir / "campaign.json", ArrayJsonPath(o.out_dir),
        o.out_dir / "slurm" / "campaign.sbatch", o.out_dir / "slurm" / ".lock"}) {
    std::filesystem::remove(file, ec);
  }
  // The directories only when nothing else is in them (remove() refuses a non-empty one).
  std::filesystem::remove(o.out_dir / "slurm", ec);
  std::filesystem::remove(o.out_dir, ec);
}

std::filesystem::path FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate)) {
      return candidate;
    }
  }
  return {};
}

std::string SubmitSlurmArray(const SlurmPlan& plan, const SlurmOptions& o) {
  const Captured c = RunCapture({"sbatch", "--parsable", plan.script.string()});
  const std::string output = Trimmed(c.output);
  if (c.status != 0) {
    throw std::runtime_error("sbatch " + plan.script.string() + " failed" +
                             (c.status == 127 ? " (is Slurm's sbatch on PATH?)" : "") + ": " +
                             output);
  }
  // --parsable: "JOBID" or "JOBID;CLUSTER" (possibly after warning lines).
  std::string last =
      output.substr(output.rfind('\n') == std::string::npos ? 0 : output.rfind('\n') + 1);
  const std::string id = last.substr(0, last.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw std::runtime_error("sbatch printed no job id: " + output);
  }
  nlohmann::ordered_json a;
  try {
    a = nlohmann::ordered_json::parse(ReadTextFile(ArrayJsonPath(o.out_dir)));
    a.at("job_ids").push_back(id);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(ArrayJsonPath(o.out_dir).string() + ": field 'job_ids': " + e.what() +
                             " (job " + id + " was submitted)");
  }
  common::WriteFileAtomically(ArrayJsonPath(o.out_dir), a.dump(2) + "\n");
  return id;
}

std::vector<std::string> ActiveSlurmJobs(const SlurmOptions& o) {
  std::vector<std::string> active;
  if (!std::filesystem::exists(ArrayJsonPath(o.out_dir))) return active;
  std::vector<std::string> ids;
  try {
    ids = nlohmann::json::parse(ReadTextFile(ArrayJsonPath(o.out_dir)))
              .at("job_ids")
              .get<std::vector<std::string>>();
  } catch (const std::exception& e) {
    throw std::runtime_error(ArrayJsonPath(o.out_dir).string() + ": field 'job_ids': " + e.what());
  }
  for (const std::string& id : ids) {
    const Captured c = RunCapture({"squeue", "--noheader", "--jobs", id, "--format", "%T"});
    if (c.status == 0 && !Trimmed(c.output).empty()) active.push_back(id);
  }
  return active;
}

void WaitForSlurmJob(const std::string& job_id, const CampaignSpec& spec, const SlurmOptions& o,
                     std::ostream* progress) {
  const auto start = Clock::now();
  double interval_s = 0.5;
  int failures = 0;
  int last_done = -1;
  auto last_print = Clock::now() - std::chrono::hours(1);
  for (;;) {
    const Captured c = RunCapture({"squeue", "--noheader", "--jobs", job_id, "--format", "%T"});
    const std::string output = Trimmed(c.output);
    if (c.status == 0) {
      failures = 0;
    } else if (output.find("Invalid job id") != std::string::npos) {
      return;  // already purged from the controller's memory: finished
    } else if (++failures >= 5) {
      throw std::runtime_error("squeue keeps failing while waiting for job " + job_id + ": " +
                               output);
    }
    if (c.status == 0 && output.empty()) return;  // no task of the job is queued or running
    if (progress != nullptr) {
      int done = 0, planned = 0;
      for (const ShardStatus& st : SlurmShardStatus(spec, o)) {
        done += st.done;
        planned += st.planned;
      }
      int running = 0, pending = 0;
      std::istringstream lines(output);
      for (std::string state; std::getline(lines, state);) {
        if (state == "RUNNING") ++running;
        if (state == "PENDING") ++pending;
      }
      const double since = std::chrono::duration<double>(Clock::now() - last_print).count();
      if (done != last_done || since >= o.progress_every_s) {
        *progress << "slurm job " << job_id << ": " << done << "/" << planned << " episodes done; "
                  << running << " task(s) running" << (pending > 0 ? ", more pending" : "") << "\n"
                  << std::flush;
        last_done = done;
        last_print = Clock::now();
      }
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(interval_s));
    // Every 0.5 s for the first 10 s (a short array is not kept waiting), then backing off to
    // 30 s (a long one does not load the controller).
    if (std::chrono::duration<double>(Clock::now() - start).count() > 10.0) {
      interval_s = std::min(interval_s * 1.5, 30.0);
    }
  }
}

int MergeSlurmShards(const CampaignSpec& spec, const SlurmOptions& o) {
  std::string incomplete;
  std::vector<std::filesystem::path> dirs;
  for (const ShardStatus& st : SlurmShardStatus(spec, o)) {
    dirs.push_back(SlurmShardDir(o.out_dir, st.index));
    if (!st.complete()) {
      incomplete += "\n  array task " + std::to_string(st.index) + ": " + std::to_string(st.done) +
                    " of " + std::to_string(st.planned) + " episodes (log: " +
                    (o.out_dir / "slurm" / ("task-" + std::to_string(st.index) + ".log")).string() +
                    ")";
    }
  }
  if (!incomplete.empty()) {
    throw std::runtime_error(
        "the Slurm array finished but not every shard is complete (a drained node, a task over "
        "its time limit or a cancelled task runs nothing and still reports done):" +
        incomplete + "\nresubmit what is missing with the same command and --resume");
  }
  return MergeCampaigns(dirs, o.out_dir, /*require_complete=*/true);
}

}  // namespace vantage::sim
