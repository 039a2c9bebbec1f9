// A seeded mutation fuzzer over the readers of user input: scene files, perception and decision
// parameters, object.yaml, PCD files (the three PCD readers), URDF and results.jsonl lines.
//
//   fuzz_readers READER SECONDS SEED
//
// It replays the kept regression inputs (tests/fuzz/regressions/READER/*) first, then mutates
// a corpus of valid inputs for SECONDS (bit flips, byte values, insertions, deletions, copies,
// splices, line swaps, numbers replaced by extreme ones). An input whose outcome is new (the
// refusal message with its numbers blanked) joins the corpus, so mutation goes on from there.
// A reader must accept the input or throw a std::exception whose message names the input; a
// signal, a std::bad_alloc or std::length_error (an allocation the input drove), a message
// that names no input, or an input that takes more than 10 s, is a failure: the input is
// written to fuzz-crash-READER-* in the working directory (keep it as a regression case) and
// the program exits 1. Prints the executions, the distinct outcomes and the corpus size.
// The same seed and duration-bounded run are deterministic up to where the time runs out.

#include <signal.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <new>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/core/pcd_check.h"
#include "planner/decision/params.h"
#include "planner/decision/params_yaml.h"
#include "planner/objects/object_database.h"
#include "planner/perception/params.h"
#include "planner/perception/pcd_io.h"
#include "sim/campaign/results.h"
#include "sim/objects/class_catalog.h"
#include "sim/robot/package_paths.h"
#include "sim/robot/robot_model.h"
#include "sim/world/scene.h"

namespace fs = std::filesystem;
using namespace vantage;

namespace {

// The input being run, for the signal handler to save.
std::string g_current;
std::string g_reader;

void SaveCurrentAndDie(int signal_number) {
  char name[128];
  std::snprintf(name, sizeof(name), "fuzz-crash-%s-signal-%d", g_reader.c_str(), signal_number);
  FILE* f = std::fopen(name, "wb");
  if (f != nullptr) {
    std::fwrite(g_current.data(), 1, g_current.size(), f);
    std::fclose(f);
  }
  const char message[] = "fuzz_readers: FAILED: a signal while reading an input (saved)\n";
  [[maybe_unused]] const ssize_t n = ::write(2, message, sizeof(message) - 1);
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Spit(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// One reader under test: its corpus, the name its messages must contain, and the call.
struct Reader {
  std::vector<std::string> corpus;
  std::string name;  // every refusal message must contain it
  std::function<void(const std::string&)> run;
};

constexpr const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="chain">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base">
    <visual><geometry><box size="0.2 0.4 0.6"/></geometry><material name="red"/></visual>
    <collision><origin xyz="0 0 0.3"/><geometry><box size="0.2 0.4 0.6"/></geometry></collision>
  </link>
  <link name="arm"><collision><geometry><cylinder radius="0.05" length="1.0"/></geometry></collision></link>
  <link name="tip"><visual><geometry><sphere radius="0.1"/></geometry></visual></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="1 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="3" effort="10"/>
  </joint>
  <joint name="extend" type="prismatic">
    <parent link="arm"/><child link="tip"/><origin xyz="0.5 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" velocity="1" effort="10"/>
  </joint>
</robot>
)";

std::string AsciiPcd(const std::string& fields, const std::string& size, const std::string& type,
                     const std::vector<std::string>& rows) {
  std::string count;
  for (std::size_t i = 0,
                   n = static_cast<std::size_t>(std::count(fields.begin(), fields.end(), ' ') + 1);
       i < n; ++i) {
    count += i == 0 ? "1" : " 1";
  }
  std::string out = "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " +
                    type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(rows.size()) +
                    "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(rows.size()) +
                    "\nDATA ascii\n";
  for (const std::string& r : rows) out += r + "\n";
  return out;
}

std::map<std::string, Reader> MakeReaders(const fs::path& source, const fs::path& work) {
  std::map<std::string, Reader> readers;

  Reader scene;
  scene.name = "fuzz-scene.yaml";
  for (const auto& e : fs::directory_iterator(source / "assets" / "scenes")) {
    if (e.path().extension() == ".yaml") scene.corpus.push_back(Slurp(e.path()));
  }
  std::sort(scene.corpus.begin(), scene.corpus.end());
  scene.run = [](const std::string& text) { sim::ParseScene(text, "fuzz-scene.yaml"); };
  readers["scene"] = scene;

  Reader perception;
  perception.name = "fuzz-perception.yaml";
  perception.corpus = {planner::ToYaml(planner::PerceptionParams{}), "voxel_m: 0.004\n"};
  perception.run = [](const std::string& text) {
    planner::PerceptionParamsFromYaml(text, "fuzz-perception.yaml");
  };
  readers["perception_params"] = perception;

  Reader decision;
  decision.name = "fuzz-decision.yaml";
  decision.corpus = {planner::ToYaml(planner::DecisionParams{}),
                     "utility_threshold: 0.9\nbelief: {fitness_threshold_m: 0.015}\n"};
  decision.run = [](const std::string& text) {
    YAML::Node node;
    try {
      node = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(std::string("fuzz-decision.yaml: ") + e.what());
    }
    planner::DecisionParams params;
    if (node.IsNull()) return;
    planner::ApplyDecisionYaml(node, "fuzz-decision.yaml", params);
  };
  readers["decision_params"] = decision;

  // object.yaml: a copy of the mug's class folder whose object.yaml is replaced each time.
  Reader object;
  const fs::path mug = work / "mug";
  fs::remove_all(mug);
  fs::copy(source / "assets" / "objects" / "mug", mug, fs::copy_options::recursive);
  object.name = (mug / "object.yaml").string();
  object.corpus = {Slurp(mug / "object.yaml")};
  object.run = [mug](const std::string& text) {
    Spit(mug / "object.yaml", text);
    planner::LoadObjectClass(mug);
  };
  readers["object_yaml"] = object;

  Reader catalog;
  catalog.name = "fuzz-catalog.yaml";
  catalog.corpus = {Slurp(source / "assets" / "classes" / "kitchen.yaml")};
  catalog.run = [](const std::string& text) {
    sim::ClassCatalogFromYaml(text, "fuzz-catalog.yaml");
  };
  readers["class_catalog"] = catalog;

  // PCD: the same bytes through the three readers that hand files to PCL.
  Reader pcd;
  const fs::path pcd_file = work / "fuzz.pcd";
  pcd.name = pcd_file.string();
  pcd.corpus = {AsciiPcd("x y z", "4 4 4", "F F F", {"0 0 0", "0.1 0.2 0.3", "1 2 3"}),
                AsciiPcd("x y z vp_x vp_y vp_z label", "4 4 4 4 4 4 4", "F F F F F F U",
                         {"0 0 0.8 1 0 1.1 3", "0.1 0 0.75 1 0 1.1 0"}),
                AsciiPcd("x y z normal_x normal_y normal_z label", "4 4 4 4 4 4 4", "F F F F F F U",
                         {"0 0 0 0 0 1 0", "0.01 0 0 1 0 0 1"}),
                Slurp(source / "assets" / "objects" / "mug" / "template.pcd").substr(0, 4096)};
  pcd.run = [pcd_file](const std::string& bytes) {
    Spit(pcd_file, bytes);
    std::string first_error;
    const auto attempt = [&](const std::function<void()>& f) {
      try {
        f();
      } catch (const std::bad_alloc&) {
        throw;
      } catch (const std::length_error&) {
        throw;
      } catch (const std::exception& e) {
        if (first_error.empty()) first_error = e.what();
        if (std::string(e.what()).find(pcd_file.string()) == std::string::npos) throw;
      }
    };
    attempt([&] { planner::LoadPcdPoints(pcd_file); });
    attempt([&] { planner::ReadLabeledPcd(pcd_file); });
    attempt([&] { planner::ReadTemplateCloud(pcd_file); });
    if (!first_error.empty()) throw std::runtime_error(first_error);
  };
  readers["pcd"] = pcd;

  Reader urdf;
  urdf.name = "fuzz.urdf";
  urdf.corpus = {kUrdf};
  urdf.run = [work](const std::string& text) {
    sim::RobotModel::FromString(text, work, sim::PackagePaths{}, "fuzz.urdf");
  };
  readers["urdf"] = urdf;

  // results.jsonl: every line through the reader a campaign resumes from.
  Reader results;
  const fs::path results_file = work / "results.jsonl";
  results.name = results_file.string();
  sim::ResultLine line;
  line.seed = 3;
  line.policy = "greedy";
  line.result = "success";
  line.observations = 2;
  line.cost = 2.4;
  std::string text = line.ToJsonLine() + "\n";
  line.seed = 4;
  line.result = "gave_up";
  line.reason = "no_feasible_grasp: none of 8 grasps";
  line.reason_kind = "no_feasible_grasp";
  text += line.ToJsonLine() + "\n";
  results.corpus = {text};
  results.run = [results_file](const std::string& bytes) {
    Spit(results_file, bytes);
    int bad = 0;
    std::size_t valid = 0;
    sim::ReadResults(results_file, &bad, &valid);
  };
  readers["results"] = results;
  return readers;
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string Mutate(std::string s, const std::vector<std::string>& corpus) {
    const int rounds = 1 + static_cast<int>(Below(4));
    for (int r = 0; r < rounds; ++r) s = Once(std::move(s), corpus);
    if (s.size() > (1u << 20)) s.resize(1u << 20);
    return s;
  }

 private:
  std::uint64_t Below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }

  std::string Once(std::string s, const std::vector<std::string>& corpus) {
    static const char* const kNumbers[] = {"nan",
                                           ".nan",
                                           "-.inf",
                                           ".inf",
                                           "inf",
                                           "-1",
                                           "0",
                                           "-0",
                                           "1e308",
                                           "1e30",
                                           "-1e30",
                                           "1e-300",
                                           "4294967296",
                                           "4000000000",
                                           "2147483648",
                                           "-2147483649",
                                           "9223372036854775808",
                                           "99999999999",
                                           "3",
                                           "255",
                                           "65536",
                                           "1e6",
                                           "0x10",
                                           "~",
                                           "[]",
                                           "{}",
                                           "'",
                                           "\"",
                                           "..",
                                           "../../etc/passwd",
                                           "/dev/zero"};
    const std::size_t n = s.size();
    switch (Below(9)) {
      case 0:  // flip a bit
        if (n > 0) s[Below(n)] ^= static_cast<char>(1 << Below(8));
        break;
      case 1:  // an interesting byte
        if (n > 0) {
          static const char kBytes[] = {'\0', '\n', ' ', '-', '.', '9', ':', '[', '{', '\xff', '#'};
          s[Below(n)] = kBytes[Below(sizeof(kBytes))];
        }
        break;
      case 2: {  // insert random bytes
        const std::size_t at = Below(n + 1);
        std::string bytes(1 + Below(8), '\0');
        for (char& c : bytes) c = static_cast<char>(Below(256));
        s.insert(at, bytes);
        break;
      }
      case 3:  // delete a range
        if (n > 0) {
          const std::size_t at = Below(n);
          s.erase(at, 1 + Below(std::min<std::size_t>(n - at, 64)));
        }
        break;
      case 4:  // copy a range elsewhere
        if (n > 0) {
          const std::size_t at = Below(n);
          const std::string piece = s.substr(at, 1 + Below(64));
          s.insert(Below(n + 1), piece);
        }
        break;
      case 5: {  // splice with another corpus entry
        const std::string& other = corpus[Below(corpus.size())];
        const std::size_t cut = Below(n + 1);
        s = s.substr(0, cut) + other.substr(Below(other.size() + 1));
        break;
      }
      case 6:
      case 7: {  // a number replaced by an extreme one
        std::vector<std::pair<std::size_t, std::size_t>> numbers;
        for (std::size_t i = 0; i < n;) {
          if ((s[i] >= '0' && s[i] <= '9') || s[i] == '.' || s[i] == '-') {
            std::size_t j = i;
            while (j < n &&
                   ((s[j] >= '0' && s[j] <= '9') || s[j] == '.' || s[j] == '-' || s[j] == 'e')) {
              ++j;
            }
            numbers.emplace_back(i, j - i);
            i = j;
          } else {
            ++i;
          }
        }
        if (!numbers.empty()) {
          const auto [at, len] = numbers[Below(numbers.size())];
          s.replace(at, len, kNumbers[Below(sizeof(kNumbers) / sizeof(kNumbers[0]))]);
        }
        break;
      }
      case 8: {  // swap or duplicate a line
        std::vector<std::size_t> starts = {0};
        for (std::size_t i = 0; i < n; ++i) {
          if (s[i] == '\n' && i + 1 < n) starts.push_back(i + 1);
        }
        const std::size_t a = starts[Below(starts.size())];
        const std::size_t a_end = s.find('\n', a);
        const std::string line =
            s.substr(a, a_end == std::string::npos ? std::string::npos : a_end - a + 1);
        s.insert(starts[Below(starts.size())], line);
        break;
      }
    }
    return s;
  }

  std::mt19937_64 rng_;
};

// The refusal's class: its message without digits and quoted values ('...'), cut at 60
// characters, so that an outcome is a kind of refusal, not the particular bad value.
std::string OutcomeClass(std::string message, const std::string& name) {
  for (std::size_t at; (at = message.find(name)) != std::string::npos;)
    message.erase(at, name.size());
  std::string out;
  bool quoted = false;
  for (const char c : message) {
    if (c == '\'') {
      quoted = !quoted;
      continue;
    }
    if (quoted || (c >= '0' && c <= '9')) continue;
    out.push_back(c);
    if (out.size() >= 60) break;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: fuzz_readers READER SECONDS SEED\n";
    return 2;
  }
  g_reader = argv[1];
  const double seconds = std::stod(argv[2]);
  const std::uint64_t seed = std::stoull(argv[3]);
  const fs::path source = VANTAGE_SOURCE_DIR;
  const fs::path work = fs::path(VANTAGE_BINARY_DIR) / "test_output" / ("fuzz-" + g_reader);
  fs::create_directories(work);
  std::map<std::string, Reader> readers = MakeReaders(source, work);
  const auto found = readers.find(g_reader);
  if (found == readers.end()) {
    std::cerr << "fuzz_readers: unknown reader '" << g_reader << "' (known:";
    for (const auto& [name, unused] : readers) std::cerr << " " << name;
    std::cerr << ")\n";
    return 2;
  }
  Reader& reader = found->second;
  for (const int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM}) {
    ::signal(s, SaveCurrentAndDie);
  }

  std::set<std::string> outcomes;
  long long executions = 0;
  // Runs one input: "" when it is fine, else why it failed.
  const auto run = [&](const std::string& input) -> std::string {
    g_current = input;
    ++executions;
    ::alarm(10);
    std::string outcome = "accepted";
    std::string failure;
    try {
      reader.run(input);
    } catch (const std::bad_alloc& e) {
      failure = std::string("std::bad_alloc: ") + e.what();
    } catch (const std::length_error& e) {
      failure = std::string("std::length_error: ") + e.what();
    } catch (const std::exception& e) {
      outcome = e.what();
      if (outcome.find(reader.name) == std::string::npos) {
        failure = "the message names no input: " + outcome;
      }
    } catch (...) {
      failure = "an exception that is not a std::exception";
    }
    ::alarm(0);
    if (failure.empty()) {
      const bool fresh = outcomes.insert(OutcomeClass(outcome, reader.name)).second;
      if (fresh && reader.corpus.size() < 512) reader.corpus.push_back(input);
    }
    return failure;
  };
  const auto fail = [&](const std::string& why, const std::string& input) {
    const std::string name = "fuzz-crash-" + g_reader + "-" + std::to_string(executions);
    Spit(name, input);
    std::cerr << "fuzz_readers: FAILED after " << executions << " executions: " << why
              << "\n  input saved as " << fs::absolute(name).string() << "\n";
    return 1;
  };

  // The kept regression cases first, then the seeds as they are.
  const fs::path regressions = source / "tests" / "fuzz" / "regressions" / g_reader;
  int replayed = 0;
  if (fs::is_directory(regressions)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(regressions)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      const std::string input = Slurp(f);
      if (const std::string why = run(input); !why.empty())
        return fail(f.string() + ": " + why, input);
      ++replayed;
    }
  }
  const std::vector<std::string> seeds = reader.corpus;
  for (const std::string& input : seeds) {
    if (const std::string why = run(input); !why.empty()) return fail("a seed: " + why, input);
  }
  Mutator mutator(seed);
  std::mt19937_64 pick(seed ^ 0x9e3779b97f4a7c15ULL);
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
         seconds) {
    const std::string& parent = reader.corpus[pick() % reader.corpus.size()];
    const std::string input = mutator.Mutate(parent, reader.corpus);
    if (const std::string why = run(input); !why.empty()) return fail(why, input);
  }
  std::cout << "fuzz_readers " << g_reader << ": " << executions << " executions in " << seconds
            << " s (seed " << seed << "), " << replayed << " regression inputs replayed, "
            << outcomes.size() << " distinct outcomes, corpus " << reader.corpus.size()
            << " inputs; no crash, hang or unnamed refusal\n";
  return 0;
}
