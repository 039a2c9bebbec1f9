// A stand-in for `vantage episode` in the campaign runner's tests: it takes the same options the
// runner passes, writes an episode.json whose numbers follow from (seed, policy), and can crash,
// hang or fail on request, so that the runner's process isolation, timeouts and resume are
// tested without paying for physics.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

int main(int argc, char** argv) {
  long long seed = -1, crash_seed = -1, hang_seed = -1, fail_seed = -1;
  int objects = 0, sleep_ms = 0;
  bool snapshots = false;
  std::string policy, out, scene;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--snapshots") snapshots = true;
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--snapshots" || key == "--graspable") {
      --i;  // a flag: the next argument is a key
      continue;
    }
    const std::string value = argv[i + 1];
    if (key == "--seed") seed = std::stoll(value);
    if (key == "--scene") {  // a suite of scene files: the scene stands for seed 0
      seed = 0;
      scene = std::filesystem::path(value).stem().string();
    }
    if (key == "--policy") policy = value;
    if (key == "--objects") objects = std::stoi(value);
    if (key == "--out") out = value;
    if (key == "--crash-seed") crash_seed = std::stoll(value);
    if (key == "--hang-seed") hang_seed = std::stoll(value);
    if (key == "--fail-seed") fail_seed = std::stoll(value);
    if (key == "--sleep-ms") sleep_ms = std::stoi(value);
  }
  std::cout << "fake_episode";  // its command line, for the worker.log checks
  for (int i = 1; i < argc; ++i) std::cout << " " << argv[i];
  std::cout << std::endl;
  if (seed < 0 || policy.empty() || out.empty()) {
    std::cerr << "fake_episode: missing --seed, --policy or --out\n";
    return 2;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms));
  // Environmental faults, injected from outside the campaign's options (so that a --resume
  // with the same options, without the variable, finds the episode fine):
  // FAKE_EPISODE_NOSPACE=S fails seed S as a full disk does (`vantage episode` exits 75),
  // FAKE_EPISODE_NOSPACE_TEXT=S the same with exit status 1 (only the message tells),
  // FAKE_EPISODE_SIGTERM=S is killed by SIGTERM as by a user's kill.
  auto injected = [seed](const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' && std::stoll(value) == seed;
  };
  if (injected("FAKE_EPISODE_NOSPACE") || injected("FAKE_EPISODE_NOSPACE_TEXT")) {
    std::cerr << "vantage: error: cannot write " << out
              << "/episode.json: write: No space left on device\n";
    return injected("FAKE_EPISODE_NOSPACE") ? 75 : 1;
  }
  if (injected("FAKE_EPISODE_SIGTERM")) std::raise(SIGTERM);
  if (seed == crash_seed) std::abort();
  if (seed == hang_seed) {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  if (seed == fail_seed) {
    std::cerr << "vantage: error: scene of seed " << seed << " did not settle\n";
    return 1;
  }
  const bool bfs = policy == "bfs";
  nlohmann::ordered_json j;
  j["schema"] = "vantage.episode/1";
  j["inputs"] = {{"scene", scene.empty() ? "seed-" + std::to_string(seed) : scene},
                 {"seed", seed},
                 {"policy", policy},
                 {"objects", objects}};
  j["truth"] = {{"visible_fraction", 0.1 * static_cast<double>(seed % 10)}};
  const bool success = seed % 4 != 3;
  j["result"] = {{"outcome", success ? "success" : "gave_up"},
                 {"reason", success ? "" : "no action has positive gain"}};
  j["totals"] = {
      {"observations", 1 + seed % 3 + (bfs ? 2 : 0)},
      {"cost", {{"total", 1.0 + 0.25 * static_cast<double>(seed % 5) + (bfs ? 1.5 : 0.0)}}},
      {"robot_time_s", 10.0}};
  const std::filesystem::path path = std::filesystem::path(out) / "episode.json";
  std::filesystem::create_directories(out);
  std::ofstream(path) << j.dump(2) << "\n";
  // --snapshots: one step_K.png per observation, a valid 1 x 1 grey PNG each.
  static const unsigned char kPng[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00, 0x00, 0x00,
      0x00, 0x3a, 0x7e, 0x9b, 0x55, 0x00, 0x00, 0x00, 0x0a, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0x68, 0x00, 0x00, 0x00, 0x82, 0x00, 0x81, 0x77, 0xcd, 0x72, 0xb6, 0x00,
      0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  for (long long k = 0; snapshots && k < j["totals"]["observations"].get<long long>(); ++k) {
    std::ofstream(std::filesystem::path(out) / ("step_" + std::to_string(k) + ".png"),
                  std::ios::binary)
        .write(reinterpret_cast<const char*>(kPng), sizeof kPng);
  }
  return 0;
}
