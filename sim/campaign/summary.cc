#include "sim/campaign/summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

namespace vantage::sim {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

bool Finished(const ResultLine& r) { return r.result != "error" && r.result != "timeout"; }

double Mean(const std::vector<double>& v) {
  if (v.empty()) return kNan;
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// JSON has no NaN: unknown values are written as null.
nlohmann::ordered_json Num(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

void SortResults(std::vector<ResultLine>& results) {
  std::sort(results.begin(), results.end(), [](const ResultLine& a, const ResultLine& b) {
    return std::tie(a.seed, a.policy) < std::tie(b.seed, b.policy);
  });
}

std::vector<std::string> Policies(const std::vector<ResultLine>& results) {
  std::vector<std::string> policies;
  for (const ResultLine& r : results) {
    if (std::find(policies.begin(), policies.end(), r.policy) == policies.end()) {
      policies.push_back(r.policy);
    }
  }
  std::sort(policies.begin(), policies.end());
  return policies;
}

// Failures of one kind: the outcome and its reason's category (ResultLine::reason_kind).
struct FailureKind {
  std::string outcome;
  std::string kind;
  int count = 0;
  std::map<std::string, int> by_policy;
  const ResultLine* example = nullptr;  // the first in (seed, policy) order
  std::vector<long long> seeds;         // the first kMaxKindSeeds, ascending
};
constexpr std::size_t kMaxKindSeeds = 10;

// "gave_up/no_feasible_grasp"; the outcome alone when the kind repeats it or is empty.
std::string KindKey(const ResultLine& r) {
  const std::string kind =
      r.reason_kind.empty() ? DeriveReasonKind(r.result, r.reason) : r.reason_kind;
  return kind.empty() || kind == r.result ? r.result : r.result + "/" + kind;
}

// Failure kinds of `results` (sorted by seed, policy) for one policy or all (empty), most
// frequent first, ties by key.
std::vector<FailureKind> FailureKinds(const std::vector<ResultLine>& results,
                                      const std::string& policy) {
  std::map<std::string, FailureKind> by_key;
  for (const ResultLine& r : results) {
    if (r.result == "success" || (!policy.empty() && r.policy != policy)) continue;
    FailureKind& k = by_key[KindKey(r)];
    if (k.example == nullptr) {
      k.outcome = r.result;
      const std::string key = KindKey(r);
      k.kind = key.size() > r.result.size() ? key.substr(r.result.size() + 1) : r.result;
      k.example = &r;
    }
    ++k.count;
    ++k.by_policy[r.policy];
    if (k.seeds.size() < kMaxKindSeeds && (k.seeds.empty() || k.seeds.back() != r.seed)) {
      k.seeds.push_back(r.seed);
    }
  }
  std::vector<std::pair<std::string, FailureKind>> sorted(by_key.begin(), by_key.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second.count > b.second.count; });
  std::vector<FailureKind> out;
  for (auto& [key, k] : sorted) out.push_back(std::move(k));
  return out;
}

std::string KeyOf(const FailureKind& k) {
  return k.kind == k.outcome ? k.outcome : k.outcome + "/" + k.kind;
}

struct PolicyStats {
  int episodes = 0;
  int successes = 0;
  int recognized = 0;
  int recognized_known = 0;          // episodes whose line records `recognized` (version 2)
  std::vector<double> costs;         // of finished episodes
  std::vector<double> observations;  // of finished episodes
  std::map<std::string, int> outcomes;
};

PolicyStats StatsOf(const std::vector<ResultLine>& results, const std::string& policy) {
  PolicyStats s;
  for (const ResultLine& r : results) {
    if (r.policy != policy) continue;
    ++s.episodes;
    ++s.outcomes[r.result];
    if (r.Success()) ++s.successes;
    if (r.recognized >= 0) {
      ++s.recognized_known;
      s.recognized += r.recognized;
    }
    if (Finished(r)) {
      s.costs.push_back(r.cost);
      s.observations.push_back(r.observations);
    }
  }
  return s;
}

struct Paired {
  // Cost: seeds on which both policies finished; a win is a strictly lower greedy cost.
  std::vector<double> greedy_cost, bfs_cost;
  int wins = 0, ties = 0, losses = 0;
  double greedy_sum = 0.0, bfs_sum = 0.0;
  double ratio_lo = kNan, ratio_hi = kNan;  // bootstrap interval of greedy_sum / bfs_sum
  // Success: seeds with a result for both (a timeout or error is not a success).
  int both = 0, greedy_only = 0, bfs_only = 0, neither = 0;
  // Recognized: seeds where both lines record it.
  int rec_both = 0, rec_greedy_only = 0, rec_bfs_only = 0, rec_neither = 0;
  int recognized_pairs() const { return rec_both + rec_greedy_only + rec_bfs_only + rec_neither; }
  // Cost on the seeds both policies succeeded on.
  std::vector<double> greedy_won_cost, bfs_won_cost;
  double won_lo = kNan, won_hi = kNan;
  int success_pairs() const { return both + greedy_only + bfs_only + neither; }
};

double Sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

Paired PairGreedyBfs(const std::vector<ResultLine>& results, const SummaryOptions& options) {
  std::map<long long, const ResultLine*> greedy, bfs;
  for (const ResultLine& r : results) {
    if (r.policy == "greedy") greedy[r.seed] = &r;
    if (r.policy == "bfs") bfs[r.seed] = &r;
  }
  Paired p;
  for (const auto& [seed, g] : greedy) {
    const auto it = bfs.find(seed);
    if (it == bfs.end()) continue;
    const ResultLine* b = it->second;
    const bool g_won = g->Success(), b_won = b->Success();
    ++(g_won ? (b_won ? p.both : p.greedy_only) : (b_won ? p.bfs_only : p.neither));
    if (g->recognized >= 0 && b->recognized >= 0) {
      const bool g_rec = g->recognized == 1, b_rec = b->recognized == 1;
      ++(g_rec ? (b_rec ? p.rec_both : p.rec_greedy_only)
               : (b_rec ? p.rec_bfs_only : p.rec_neither));
    }
    if (g_won && b_won) {
      p.greedy_won_cost.push_back(g->cost);
      p.bfs_won_cost.push_back(b->cost);
    }
    if (!Finished(*g) || !Finished(*b)) continue;
    p.greedy_cost.push_back(g->cost);
    p.bfs_cost.push_back(b->cost);
    const double diff = g->cost - b->cost;
    if (std::abs(diff) <= 1e-9) {
      ++p.ties;
    } else if (diff < 0) {
      ++p.wins;
    } else {
      ++p.losses;
    }
    p.greedy_sum += g->cost;
    p.bfs_sum += b->cost;
  }
  std::tie(p.ratio_lo, p.ratio_hi) = BootstrapRatioInterval(
      p.greedy_cost, p.bfs_cost, options.bootstrap_resamples, options.bootstrap_seed);
  std::tie(p.won_lo, p.won_hi) = BootstrapRatioInterval(
      p.greedy_won_cost, p.bfs_won_cost, options.bootstrap_resamples, options.bootstrap_seed);
  return p;
}

std::string OcclusionBand(double visible_fraction) {
  if (visible_fraction < 0) return "unknown";
  const int lo = std::clamp(static_cast<int>(std::floor(visible_fraction * 10.0)), 0, 9);
  std::ostringstream s;
  s << lo / 10.0 << "-" << (lo + 1) / 10.0;
  return s.str();
}

// Success rate per (policy, key) for a breakdown.
template <typename KeyFn>
nlohmann::ordered_json Breakdown(const std::vector<ResultLine>& results, KeyFn key) {
  std::map<std::string, std::map<std::string, std::pair<int, int>>> table;
  for (const ResultLine& r : results) {
    auto& cell = table[key(r)][r.policy];
    ++cell.second;
    if (r.Success()) ++cell.first;
  }
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [k, per_policy] : table) {
    for (const auto& [policy, cell] : per_policy) {
      out[k][policy] = {{"episodes", cell.second},
                        {"success_rate", static_cast<double>(cell.first) / cell.second}};
    }
  }
  return out;
}

// The scene generator's effort, one entry per seed (a seed's policies share its scene).
struct Draws {
  int seeds = 0;
  std::map<int, int> histogram;  // draws → seeds
  int max_draws = 0, max_views = 0;
  double mean_draws = kNan, mean_views = kNan;
};

Draws DrawsOf(const std::vector<ResultLine>& results) {
  Draws d;
  std::set<long long> seen;
  double draws = 0.0, views = 0.0;
  int with_views = 0;
  for (const ResultLine& r : results) {
    if (r.scene_draws < 0 || !seen.insert(r.seed).second) continue;
    ++d.seeds;
    ++d.histogram[r.scene_draws];
    d.max_draws = std::max(d.max_draws, r.scene_draws);
    draws += r.scene_draws;
    if (r.scene_start_views >= 0) {
      ++with_views;
      views += r.scene_start_views;
      d.max_views = std::max(d.max_views, r.scene_start_views);
    }
  }
  if (d.seeds > 0) d.mean_draws = draws / d.seeds;
  if (with_views > 0) d.mean_views = views / with_views;
  return d;
}

double TimedEpisodes(const std::vector<ResultLine>& results, const SummaryOptions& options) {
  return static_cast<double>(options.timed_episodes >= 0 ? options.timed_episodes
                                                         : static_cast<int>(results.size()));
}

}  // namespace

std::string FailureKindKey(const ResultLine& r) { return KindKey(r); }

std::pair<double, double> WilsonInterval(int successes, int trials, double z) {
  if (trials <= 0) return {0.0, 1.0};
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double center = (p + z2 / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denom;
  return {std::max(0.0, center - half), std::min(1.0, center + half)};
}

std::pair<double, double> BootstrapRatioInterval(const std::vector<double>& a,
                                                 const std::vector<double>& b, int resamples,
                                                 std::uint64_t seed, double confidence) {
  if (a.empty() || a.size() != b.size() || resamples <= 0) return {kNan, kNan};
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, a.size() - 1);
  std::vector<double> ratios;
  ratios.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    double sa = 0.0, sb = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::size_t k = pick(rng);
      sa += a[k];
      sb += b[k];
    }
    if (sb > 0.0) ratios.push_back(sa / sb);
  }
  if (ratios.empty()) return {kNan, kNan};
  std::sort(ratios.begin(), ratios.end());
  const double tail = (1.0 - confidence) / 2.0;
  auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(std::floor(q * static_cast<double>(ratios.size() - 1)));
    return ratios[i];
  };
  return {at(tail), at(1.0 - tail)};
}

double McNemarExactP(int b, int c) {
  if (b < 0 || c < 0) return kNan;
  const int n = b + c;
  if (n == 0) return 1.0;
  // 2 · P(X ≤ min(b, c)) for X ~ Binomial(n, 1/2). Up to n = 1000 the terms C(n, k) / 2^n by
  // their recurrence (exact while C(n, k) < 2^53, so small tables give exact p), beyond by
  // log-binomials (2^-n would underflow).
  const int k_max = std::min(b, c);
  double tail = 0.0;
  if (n <= 1000) {
    double term = std::ldexp(1.0, -n);
    for (int k = 0; k <= k_max; ++k) {
      tail += term;
      term = term * (n - k) / (k + 1);
    }
  } else {
    for (int k = 0; k <= k_max; ++k) {
      tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) -
                       n * std::log(2.0));
    }
  }
  return std::min(1.0, 2.0 * tail);
}

double Median(std::vector<double> values) {
  if (values.empty()) return kNan;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

namespace {

// The truth-probe totals of `policy`'s episodes that carry them, in seed order.
std::vector<const TruthProbeTotals*> ProbeTotalsOf(const std::vector<ResultLine>& results,
                                                   const std::string& policy) {
  std::vector<const TruthProbeTotals*> out;
  for (const ResultLine& r : results) {
    if (r.policy == policy && r.truth_probe) out.push_back(&*r.truth_probe);
  }
  return out;
}

}  // namespace

std::string SummaryJson(std::vector<ResultLine> results, const SummaryOptions& options) {
  SortResults(results);
  nlohmann::ordered_json j;
  j["schema"] = "vantage.summary/1";
  j["episodes"] = results.size();
  std::set<long long> seeds;
  for (const ResultLine& r : results) seeds.insert(r.seed);
  j["seeds"] = seeds.size();
  if (options.to_redo > 0) j["to_redo"] = options.to_redo;
  nlohmann::ordered_json policies = nlohmann::ordered_json::object();
  for (const std::string& policy : Policies(results)) {
    const PolicyStats s = StatsOf(results, policy);
    const auto [lo, hi] = WilsonInterval(s.successes, s.episodes);
    nlohmann::ordered_json p;
    p["episodes"] = s.episodes;
    p["successes"] = s.successes;
    p["success_rate"] = s.episodes > 0 ? static_cast<double>(s.successes) / s.episodes : 0.0;
    p["success_rate_wilson95"] = {lo, hi};
    // recognized: over the episodes that record it (null rates when none does).
    p["recognized"] = s.recognized;
    p["recognized_episodes"] = s.recognized_known;
    if (s.recognized_known > 0) {
      const auto [rlo, rhi] = WilsonInterval(s.recognized, s.recognized_known);
      p["recognized_rate"] = static_cast<double>(s.recognized) / s.recognized_known;
      p["recognized_rate_wilson95"] = {rlo, rhi};
    } else {
      p["recognized_rate"] = nullptr;
      p["recognized_rate_wilson95"] = {nullptr, nullptr};
    }
    p["cost_mean"] = Num(Mean(s.costs));
    p["cost_median"] = Num(Median(s.costs));
    p["observations_mean"] = Num(Mean(s.observations));
    p["observations_median"] = Num(Median(s.observations));
    p["outcomes"] = s.outcomes;
    // Failures grouped by kind (outcome and reason category), most frequent first.
    nlohmann::ordered_json reasons = nlohmann::ordered_json::object();
    for (const FailureKind& k : FailureKinds(results, policy)) {
      reasons[KeyOf(k)] = {{"outcome", k.outcome},
                           {"kind", k.kind},
                           {"count", k.count},
                           {"example", k.example->reason},
                           {"seeds", k.seeds}};
    }
    p["failure_reasons"] = reasons;
    p["truth_probe"] = TruthProbeAggregate(ProbeTotalsOf(results, policy));
    policies[policy] = p;
  }
  j["policies"] = policies;
  nlohmann::ordered_json kinds = nlohmann::ordered_json::array();
  for (const FailureKind& k : FailureKinds(results, "")) {
    kinds.push_back({{"outcome", k.outcome},
                     {"kind", k.kind},
                     {"count", k.count},
                     {"by_policy", k.by_policy},
                     {"example",
                      {{"seed", k.example->seed},
                       {"policy", k.example->policy},
                       {"reason", k.example->reason}}}});
  }
  j["failure_kinds"] = kinds;
  const Paired paired = PairGreedyBfs(results, options);
  if (paired.success_pairs() > 0) {
    const double sg = paired.greedy_sum, sb = paired.bfs_sum;
    const double lo = paired.ratio_lo, hi = paired.ratio_hi;
    const double wg = Sum(paired.greedy_won_cost), wb = Sum(paired.bfs_won_cost);
    j["greedy_vs_bfs"] = {
        {"paired_seeds", paired.greedy_cost.size()},
        {"cost_ratio", Num(sb > 0 ? sg / sb : kNan)},
        {"cost_ratio_bootstrap95", {Num(lo), Num(hi)}},
        {"wins", paired.wins},
        {"ties", paired.ties},
        {"losses", paired.losses},
        {"success",
         {{"paired_seeds", paired.success_pairs()},
          {"both", paired.both},
          {"greedy_only", paired.greedy_only},
          {"bfs_only", paired.bfs_only},
          {"neither", paired.neither},
          {"mcnemar_exact_p", Num(McNemarExactP(paired.greedy_only, paired.bfs_only))}}},
        {"recognized",
         {{"paired_seeds", paired.recognized_pairs()},
          {"both", paired.rec_both},
          {"greedy_only", paired.rec_greedy_only},
          {"bfs_only", paired.rec_bfs_only},
          {"neither", paired.rec_neither},
          {"mcnemar_exact_p", paired.recognized_pairs() > 0
                                  ? Num(McNemarExactP(paired.rec_greedy_only, paired.rec_bfs_only))
                                  : nlohmann::ordered_json(nullptr)}}},
        {"both_succeeded",
         {{"seeds", paired.greedy_won_cost.size()},
          {"cost_ratio", Num(wb > 0 ? wg / wb : kNan)},
          {"cost_ratio_bootstrap95", {Num(paired.won_lo), Num(paired.won_hi)}}}}};
  }
  if (options.wall_hours > 0.0) {
    const double episodes = TimedEpisodes(results, options);
    nlohmann::ordered_json t;
    t["episodes_per_hour"] = episodes / options.wall_hours;
    t["jobs"] = options.jobs;
    t["episodes"] = static_cast<long long>(episodes);
    t["wall_hours"] = options.wall_hours;
    if (options.episode_wall_s > 0.0 && episodes > 0) {
      t["mean_episode_wall_s"] = options.episode_wall_s / episodes;
    }
    if (options.episode_cpu_s > 0.0 && episodes > 0) {
      t["mean_episode_cpu_s"] = options.episode_cpu_s / episodes;
    }
    if (options.shards > 0) {
      t["shards"] = options.shards;
      t["aggregate_episodes_per_hour"] = options.aggregate_episodes_per_hour;
    }
    j["throughput"] = t;
  }
  if (const Draws d = DrawsOf(results); d.seeds > 0) {
    nlohmann::ordered_json histogram = nlohmann::ordered_json::object();
    for (const auto& [draws, n] : d.histogram) histogram[std::to_string(draws)] = n;
    j["scene_generation"] = {{"seeds", d.seeds},
                             {"draws_mean", Num(d.mean_draws)},
                             {"draws_max", d.max_draws},
                             {"draws_histogram", histogram},
                             {"start_views_mean", Num(d.mean_views)},
                             {"start_views_max", d.max_views}};
  }
  j["by_occlusion"] =
      Breakdown(results, [](const ResultLine& r) { return OcclusionBand(r.visible_fraction); });
  j["by_objects"] =
      Breakdown(results, [](const ResultLine& r) { return std::to_string(r.objects); });
  j["by_target_class"] = Breakdown(results, [](const ResultLine& r) {
    return r.target_class.empty() ? std::string("unknown") : r.target_class;
  });
  // Whether the episode could be won at all: policies differ only on the graspable scenes.
  j["by_oracle_graspable"] = Breakdown(results, [](const ResultLine& r) {
    return std::string(r.oracle_graspable < 0    ? "unknown"
                       : r.oracle_graspable == 1 ? "graspable"
                                                 : "ungraspable");
  });
  return j.dump(2) + "\n";
}

namespace {

// Per policy: success and recognition with their Wilson intervals, cost and observations.
void MdPolicyTable(std::ostringstream& md, const std::vector<ResultLine>& results) {
  md << "| policy | episodes | success | 95 % Wilson | recognized | 95 % Wilson | cost mean | "
        "cost median | obs mean | obs median |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& policy : Policies(results)) {
    const PolicyStats s = StatsOf(results, policy);
    const auto [lo, hi] = WilsonInterval(s.successes, s.episodes);
    md << "| " << policy << " | " << s.episodes << " | "
       << (s.episodes > 0 ? static_cast<double>(s.successes) / s.episodes : 0.0) << " | [" << lo
       << ", " << hi << "] | ";
    if (s.recognized_known > 0) {
      const auto [rlo, rhi] = WilsonInterval(s.recognized, s.recognized_known);
      md << static_cast<double>(s.recognized) / s.recognized_known << " | [" << rlo << ", " << rhi
         << "]";
      if (s.recognized_known < s.episodes) md << " (of " << s.recognized_known << ")";
      md << " | ";
    } else {
      md << "– | – | ";
    }
    md << Mean(s.costs) << " | " << Median(s.costs) << " | " << Mean(s.observations) << " | "
       << Median(s.observations) << " |\n";
  }
  md << "\nsuccess: recognized (the planner's estimate at stop has the true class and pose "
        "modulo symmetry) and the grasp worked; recognized: whether or not a grasp existed.\n";
}

// The truth probe's aggregate per policy, when the results have one.
void MdTruthProbe(std::ostringstream& md, const std::vector<ResultLine>& results) {
  std::string probe_rows;
  for (const std::string& policy : Policies(results)) {
    probe_rows +=
        TruthProbeMarkdownRow(policy, TruthProbeAggregate(ProbeTotalsOf(results, policy)));
  }
  if (!probe_rows.empty()) {
    md << "\n## Truth probe\n\nThe true hypothesis weighed at every view with the planner's own "
          "weight function: how often each prior vetoed it (share of views, share of episodes "
          "with at least one veto), its median fitness weight, and whether the belief held it "
          "(within 2 cm and 15° modulo symmetry).\n\n"
       << TruthProbeMarkdownHeader() << probe_rows;
  }
}

// Failures by kind, most frequent first, per policy, with the first example.
void MdFailureReasons(std::ostringstream& md, const std::vector<ResultLine>& results) {
  const std::vector<FailureKind> kinds = FailureKinds(results, "");
  md << "\n## Failure reasons\n\n";
  if (kinds.empty()) {
    md << "No failures.\n";
  } else {
    md << "By kind (the outcome and its reason without numbers), most frequent first, with the "
          "first example in seed order.\n\n| kind | all";
    for (const std::string& policy : Policies(results)) md << " | " << policy;
    md << " | example |\n|---|---";
    for (std::size_t i = 0; i < Policies(results).size(); ++i) md << "|---";
    md << "|---|\n";
    for (const FailureKind& k : kinds) {
      md << "| " << KeyOf(k) << " | " << k.count;
      for (const std::string& policy : Policies(results)) {
        const auto it = k.by_policy.find(policy);
        md << " | " << (it == k.by_policy.end() ? 0 : it->second);
      }
      std::string reason = k.example->reason;
      std::replace(reason.begin(), reason.end(), '|', '/');  // a table cell
      md << " | seed " << k.example->seed << " " << k.example->policy << ": " << reason << " |\n";
    }
  }
}

// The paired comparison of greedy and BFS on the seeds both ran.
void MdGreedyVsBfs(std::ostringstream& md, const std::vector<ResultLine>& results,
                   const SummaryOptions& options) {
  const Paired paired = PairGreedyBfs(results, options);
  if (paired.success_pairs() > 0) {
    md << "\n## Greedy vs BFS on the same seeds\n\n";
    md << "Success on " << paired.success_pairs() << " paired seeds: both " << paired.both
       << ", greedy only " << paired.greedy_only << ", BFS only " << paired.bfs_only << ", neither "
       << paired.neither
       << "; exact McNemar p = " << McNemarExactP(paired.greedy_only, paired.bfs_only)
       << " (two-sided: the chance of a split of the discordant seeds at least this uneven if "
          "the policies were equally good).\n\n";
    if (paired.recognized_pairs() > 0) {
      md << "Recognized on " << paired.recognized_pairs() << " paired seeds: both "
         << paired.rec_both << ", greedy only " << paired.rec_greedy_only << ", BFS only "
         << paired.rec_bfs_only << ", neither " << paired.rec_neither
         << "; exact McNemar p = " << McNemarExactP(paired.rec_greedy_only, paired.rec_bfs_only)
         << ".\n\n";
    }
    if (!paired.greedy_won_cost.empty()) {
      const double wg = Sum(paired.greedy_won_cost), wb = Sum(paired.bfs_won_cost);
      md << "On the " << paired.greedy_won_cost.size()
         << " seeds both succeeded on: cost ratio greedy/BFS " << (wb > 0 ? wg / wb : kNan)
         << " (95 % bootstrap [" << paired.won_lo << ", " << paired.won_hi << "]).\n\n";
    }
    if (!paired.greedy_cost.empty()) {
      const double sg = paired.greedy_sum, sb = paired.bfs_sum;
      md << paired.greedy_cost.size()
         << " seeds both finished (any outcome); cost ratio greedy/BFS " << sg / sb
         << " (95 % bootstrap [" << paired.ratio_lo << ", " << paired.ratio_hi
         << "]); greedy cheaper on " << paired.wins << ", tied on " << paired.ties << ", dearer on "
         << paired.losses << ".\n";
    }
  }
}

// Episodes per hour of wall time (per shard process for merged shards); sets precision 1.
void MdThroughput(std::ostringstream& md, const std::vector<ResultLine>& results,
                  const SummaryOptions& options) {
  if (options.wall_hours > 0.0) {
    const double episodes = TimedEpisodes(results, options);
    md.precision(1);
    md << "\nThroughput: " << episodes / options.wall_hours << " episodes/hour";
    if (options.shards > 0) {
      md << " per shard process (Σ episodes / Σ shard wall times: "
         << static_cast<long long>(episodes) << " episodes in " << options.wall_hours * 3600.0
         << " s over " << options.shards << " shards, up to " << options.jobs
         << " jobs each); the shards together " << options.aggregate_episodes_per_hour
         << " episodes/hour when they run at the same time (Σ of their rates)";
    } else {
      md << " with " << options.jobs << " jobs (" << static_cast<long long>(episodes)
         << " episodes in " << options.wall_hours * 3600.0 << " s)";
    }
    if (options.episode_wall_s > 0.0 && episodes > 0) {
      md << "; an episode takes " << options.episode_wall_s / episodes
         << " s of wall time in its worker on average";
      if (options.episode_cpu_s > 0.0) {
        md << " and " << options.episode_cpu_s / episodes << " s of CPU time";
      }
    }
    md << ".\n";
  }
}

// How many scenes and start views the seeds' scene generation drew; sets precision 2.
void MdSceneDraws(std::ostringstream& md, const std::vector<ResultLine>& results) {
  if (const Draws d = DrawsOf(results); d.seeds > 0) {
    md.precision(2);
    md << "\nScene generation: " << d.seeds << " seeds drew " << d.mean_draws
       << " scenes on average (at most " << d.max_draws << ") and tried " << d.mean_views
       << " start views (at most " << d.max_views << "); seeds by draws:";
    const char* separator = " ";
    for (const auto& [draws, n] : d.histogram) {
      md << separator << draws << ": " << n;
      separator = "; ";
    }
    md << ".\n";
  }
}

// Success per value of a key: successes/episodes per policy.
template <typename Key>
void MdSuccessTable(std::ostringstream& md, const std::vector<ResultLine>& results,
                    const std::string& title, const std::string& column, Key key) {
  std::map<std::string, std::map<std::string, std::pair<int, int>>> cells;
  for (const ResultLine& r : results) {
    auto& cell = cells[key(r)][r.policy];
    ++cell.second;
    if (r.Success()) ++cell.first;
  }
  md << "\n## " << title << "\n\n| " << column;
  for (const std::string& policy : Policies(results)) md << " | " << policy;
  md << " |\n|---";
  for (std::size_t i = 0; i < Policies(results).size(); ++i) md << "|---";
  md << "|\n";
  for (const auto& [name, per_policy] : cells) {
    md << "| " << name;
    for (const std::string& policy : Policies(results)) {
      const auto it = per_policy.find(policy);
      md << " | "
         << (it == per_policy.end()
                 ? std::string("–")
                 : std::to_string(it->second.first) + "/" + std::to_string(it->second.second));
    }
    md << " |\n";
  }
}

}  // namespace

std::string SummaryMarkdown(std::vector<ResultLine> results, const SummaryOptions& options) {
  SortResults(results);
  std::ostringstream md;
  md.setf(std::ios::fixed);
  md.precision(3);
  md << "# Campaign summary\n\n" << results.size() << " episodes.\n\n";
  if (options.to_redo > 0) {
    md << options.to_redo
       << " more failed for an environmental reason (the disk full, a signal from outside) and "
          "are left out: `vantage campaign --resume` redoes them.\n\n";
  }
  // The sections in order, on one stream (a section's precision carries into the next).
  MdPolicyTable(md, results);
  MdTruthProbe(md, results);
  MdFailureReasons(md, results);
  MdGreedyVsBfs(md, results, options);
  MdThroughput(md, results, options);
  MdSceneDraws(md, results);
  // Results from before target_class / oracle_graspable were recorded: "unknown".
  MdSuccessTable(md, results, "Success by target class", "target class", [](const ResultLine& r) {
    return r.target_class.empty() ? std::string("unknown") : r.target_class;
  });
  if (std::any_of(results.begin(), results.end(),
                  [](const ResultLine& r) { return r.oracle_graspable >= 0; })) {
    MdSuccessTable(md, results, "Success by whether the target could be grasped at all",
                   "oracle knowing the pose", [](const ResultLine& r) {
                     return std::string(r.oracle_graspable < 0    ? "unknown"
                                        : r.oracle_graspable == 1 ? "could grasp it"
                                                                  : "could not");
                   });
  }
  return md.str();
}

}  // namespace vantage::sim
