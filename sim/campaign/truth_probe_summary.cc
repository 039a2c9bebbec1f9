#include "sim/campaign/truth_probe_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace vantage::sim {
namespace {

using Json = nlohmann::ordered_json;

// The q-quantile by linear interpolation between order statistics; NaN when empty.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Json Num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

std::string Percent(const Json& v) {
  if (!v.is_number()) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * v.get<double>());
  return buf;
}

std::string Fixed(const Json& v) {
  if (!v.is_number()) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v.get<double>());
  return buf;
}

}  // namespace

Json TruthProbeTotals::ToJson() const {
  Json vetoed;
  for (int p = 0; p < 4; ++p) vetoed[kTruthProbePriors[p]] = vetoes[p];
  vetoed["any"] = any_veto;
  return Json{{"views", views},
              {"vetoes", vetoed},
              {"fitness_weights", fitness_weights},
              {"generated", generated},
              {"final_rank", final_rank}};
}

std::optional<TruthProbeTotals> TruthProbeTotals::FromJson(const nlohmann::json& j) {
  if (j.is_null() || !j.is_object()) return std::nullopt;
  TruthProbeTotals t;
  t.views = j.at("views").get<int>();
  const nlohmann::json& v = j.at("vetoes");
  for (int p = 0; p < 4; ++p) t.vetoes[p] = v.at(kTruthProbePriors[p]).get<int>();
  t.any_veto = v.at("any").get<int>();
  t.fitness_weights = j.at("fitness_weights").get<std::vector<double>>();
  t.generated = j.at("generated").get<bool>();
  t.final_rank = j.at("final_rank").get<int>();
  return t;
}

bool TruthProbeTotals::operator==(const TruthProbeTotals& o) const {
  return views == o.views && std::equal(vetoes, vetoes + 4, o.vetoes) && any_veto == o.any_veto &&
         fitness_weights == o.fitness_weights && generated == o.generated &&
         final_rank == o.final_rank;
}

Json TruthProbeAggregate(const std::vector<const TruthProbeTotals*>& totals) {
  if (totals.empty()) return Json(nullptr);
  const double episodes = static_cast<double>(totals.size());
  int views = 0;
  for (const TruthProbeTotals* t : totals) views += t->views;
  Json priors;
  auto rates = [&](auto count_views, auto vetoed_episode) {
    int v = 0, e = 0;
    for (const TruthProbeTotals* t : totals) {
      v += count_views(*t);
      e += vetoed_episode(*t) ? 1 : 0;
    }
    return Json{{"views_vetoed", v},
                {"view_rate", views > 0 ? Json(v / static_cast<double>(views)) : Json(nullptr)},
                {"episodes_vetoed", e},
                {"episode_rate", e / episodes}};
  };
  for (int p = 0; p < 4; ++p) {
    priors[kTruthProbePriors[p]] =
        rates([p](const TruthProbeTotals& t) { return t.vetoes[p]; },
              [p](const TruthProbeTotals& t) { return t.vetoes[p] > 0; });
  }
  priors["any"] = rates([](const TruthProbeTotals& t) { return t.any_veto; },
                        [](const TruthProbeTotals& t) { return t.any_veto > 0; });
  std::vector<double> weights;
  for (const TruthProbeTotals* t : totals) {
    weights.insert(weights.end(), t->fitness_weights.begin(), t->fitness_weights.end());
  }
  const double at_least_09 =
      weights.empty() ? std::nan("") : std::count_if(weights.begin(), weights.end(), [](double w) {
                                         return w >= 0.9;
                                       }) / static_cast<double>(weights.size());
  int generated = 0, in_belief = 0, map = 0;
  for (const TruthProbeTotals* t : totals) {
    generated += t->generated ? 1 : 0;
    in_belief += t->final_rank > 0 ? 1 : 0;
    map += t->final_rank == 1 ? 1 : 0;
  }
  return Json{{"episodes", totals.size()},
              {"views", views},
              {"priors", priors},
              {"fitness_weight",
               {{"median", Num(Quantile(weights, 0.5))},
                {"p10", Num(Quantile(weights, 0.1))},
                {"p25", Num(Quantile(weights, 0.25))},
                {"p75", Num(Quantile(weights, 0.75))},
                {"share_at_least_0_9", Num(at_least_09)}}},
              {"generated_rate", generated / episodes},
              {"in_belief_at_end_rate", in_belief / episodes},
              {"most_probable_at_end_rate", map / episodes}};
}

std::string TruthProbeMarkdownHeader() {
  return "| policy | episodes | views | collision | visibility | free_space | shape | any prior "
         "| median fitness weight | truth generated | in belief at end | MAP at end |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

std::string TruthProbeMarkdownRow(const std::string& policy, const Json& agg) {
  if (agg.is_null()) return "";
  std::ostringstream row;
  row << "| " << policy << " | " << agg["episodes"].get<int>() << " | " << agg["views"].get<int>()
      << " |";
  for (const char* p : {"collision", "visibility", "free_space", "shape", "any"}) {
    const Json& r = agg["priors"][p];
    row << " " << Percent(r["view_rate"]) << " of views, " << Percent(r["episode_rate"])
        << " of episodes |";
  }
  row << " " << Fixed(agg["fitness_weight"]["median"]) << " | " << Percent(agg["generated_rate"])
      << " | " << Percent(agg["in_belief_at_end_rate"]) << " | "
      << Percent(agg["most_probable_at_end_rate"]) << " |\n";
  return row.str();
}

}  // namespace vantage::sim
