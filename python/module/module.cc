// The extension module `vantage._vantage`: episodes run by the C++ loop with the GIL released,
// Python policies called back under it. python/vantage/__init__.py is the package's face.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/atomic_file.h"
#include "python/bridge/policy_bridge.h"
#include "sim/campaign/process.h"
#include "tools/vantage/episode_args.h"

namespace vantage::python {
namespace {

using namespace pybind11::literals;

// A fresh directory for an episode whose files the caller does not keep.
std::filesystem::path TemporaryDirectory() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern =
      (std::filesystem::path(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") / "vantage-XXXXXX")
          .string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary directory in " + pattern);
  }
  return pattern;
}

// The text of a path-like argument (str or os.PathLike), or empty for None.
std::string PathArgument(const py::object& value, const char* name) {
  if (value.is_none()) return "";
  const py::object fspath = py::module_::import("os").attr("fspath");
  try {
    return fspath(value).cast<std::string>();
  } catch (const py::error_already_set&) {
    throw py::type_error(std::string(name) + ": expected a path, not a " +
                         py::str(py::type::of(value).attr("__name__")).cast<std::string>());
  }
}

// vantage._vantage.PolicyError (created by the module's init).
py::object& PolicyErrorType() {
  static py::object* type = new py::object();  // never destroyed: outlives the interpreter
  return *type;
}

// Runs the C++ part without the GIL; a policy's failure reaches Python as PolicyError (with the
// policy's own traceback in its message).
template <typename F>
auto WithoutGil(const py::object& policy_error, F&& body) -> decltype(body()) {
  std::string message;
  try {
    py::gil_scoped_release release;
    return body();
  } catch (const PolicyError& e) {
    message = e.what();
    if (!e.traceback().empty()) message += "\n\n" + e.traceback();
  }
  PyErr_SetString(policy_error.ptr(), message.c_str());
  throw py::error_already_set();
}

// The options run_episode and Env share, as `vantage episode` takes them.
tools::EpisodeArgs EpisodeArgsOf(const char* who, const py::object& scene,
                                 std::optional<long long> seed, int objects,
                                 const py::object& params, int threads,
                                 std::optional<std::string> visible, bool graspable,
                                 const py::object& db, const std::string& preset, bool snapshots,
                                 bool clouds, int max_observations, double settle_timeout_s,
                                 const std::vector<std::string>& ablate) {
  tools::EpisodeArgs args;
  args.scene = PathArgument(scene, "scene");
  if (args.scene.empty() == !seed.has_value()) {
    throw py::value_error(std::string(who) + ": give scene=PATH or seed=N (one of them)");
  }
  if (seed && *seed < 0) throw py::value_error(std::string(who) + ": seed must be ≥ 0");
  args.seed = seed.value_or(-1);
  args.objects = objects;
  args.visible = visible.value_or("");
  args.graspable = graspable;
  args.params = PathArgument(params, "params");
  args.db = PathArgument(db, "db");
  args.preset = preset;
  args.snapshots = snapshots;
  args.clouds = clouds;
  args.max_observations = max_observations;
  if (threads < 1) throw py::value_error(std::string(who) + ": threads must be at least 1");
  args.threads = threads;
  args.settle_timeout_s = settle_timeout_s;
  args.ablations = ablate;
  return args;
}

// Where an episode's files go: `out`, or a temporary directory removed when done.
struct OutputDir {
  OutputDir(const py::object& out)
      : keep(!out.is_none()),
        dir(keep ? std::filesystem::path(PathArgument(out, "out")) : TemporaryDirectory()) {}
  ~OutputDir() {
    if (!keep) {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  }
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  bool keep;
  std::filesystem::path dir;
};

py::object RunEpisodePython(const py::object& scene, std::optional<long long> seed, int objects,
                            const py::object& policy, const py::object& params,
                            const py::object& out, int threads, std::optional<std::string> visible,
                            bool graspable, const py::object& db, const std::string& preset,
                            bool snapshots, bool clouds, int max_observations,
                            double settle_timeout_s, const std::vector<std::string>& ablate,
                            bool log) {
  tools::EpisodeArgs args =
      EpisodeArgsOf("run_episode", scene, seed, objects, params, threads, visible, graspable, db,
                    preset, snapshots, clouds, max_observations, settle_timeout_s, ablate);
  tools::PolicyFactory factory;
  if (py::isinstance<py::str>(policy)) {
    args.policy = policy.cast<std::string>();
  } else {
    // The caller's own object, as it is (it may keep state across episodes); checked now.
    MakePythonPolicy(policy);
    std::shared_ptr<py::object> held(new py::object(policy), [](py::object* o) {
      py::gil_scoped_acquire gil;
      delete o;
    });
    factory = [held](std::function<PolicyExtras()> extras) {
      py::gil_scoped_acquire gil;
      return MakePythonPolicy(*held, std::move(extras));
    };
  }
  const OutputDir out_dir(out);
  args.out = out_dir.dir.string();
  const std::string text = WithoutGil(PolicyErrorType(), [&] {
    const sim::EpisodeSummary summary =
        tools::RunEpisodeArgs(args, log ? &std::cout : nullptr, factory);
    if (log) std::cout.flush();
    return sim::ReadTextFile(summary.episode_json);
  });
  return py::module_::import("json").attr("loads")(text);
}

// The step-by-step environment. The episode runs on a thread of its own, as run_episode would
// run it, with a policy that hands each choice to the caller: reset() and step() wait (without
// the GIL) until the loop asks for the next view or the episode ends.
class Env {
 public:
  Env(tools::EpisodeArgs args, bool needs_gains, const py::object& out)
      : args_(std::move(args)), needs_gains_(needs_gains), out_(out) {
    args_.out = out_.dir.string();
  }
  ~Env() { Stop(); }

  py::object Reset() {
    Stop();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      phase_ = Phase::kRunning;
      context_ = nullptr;
      answer_.reset();
      stop_ = false;
      error_ = nullptr;
      record_ = py::none();
      record_text_.clear();
      steps_ = 0;
    }
    worker_ = std::thread([this] { Run(); });
    return Wait();
  }

  py::tuple Step(const py::object& view) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (phase_ == Phase::kIdle) throw std::runtime_error("Env.step: call reset() first");
    if (phase_ == Phase::kDone) {
      throw std::runtime_error(
          "Env.step: the episode is over (see result(); reset() starts another)");
    }
    // Checked here, so that a wrong view raises and the episode waits for a right one.
    const std::string where = "Env.step at step " + std::to_string(steps_) + ": ";
    try {
      answer_ = ReadPolicyChoice(*context_, view, where, "got", "Env");
    } catch (const PolicyError& e) {
      throw py::value_error(e.what());
    }
    phase_ = Phase::kRunning;
    context_ = nullptr;
    ++steps_;
    lock.unlock();
    changed_.notify_all();
    py::object state = Wait();
    py::dict info;
    info["step"] = steps_;
    const bool done = state.is_none();
    if (done) info["outcome"] = record_["result"]["outcome"];
    return py::make_tuple(state, done, info);
  }

  bool Done() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return phase_ == Phase::kDone;
  }

  py::object Result() {
    if (!Done()) throw std::runtime_error("Env.result: the episode is not over yet");
    if (record_.is_none())
      throw std::runtime_error("Env.result: the episode was closed before it ended");
    return record_;
  }

  void Close() { Stop(); }

 private:
  enum class Phase { kIdle, kRunning, kWaiting, kDone };

  // The policy the loop calls: it waits for the caller's answer.
  class Handoff final : public planner::Policy {
   public:
    Handoff(Env* env) : env_(env) {}
    std::string name() const override { return "env"; }
    bool NeedsGains() const override { return env_->needs_gains_; }
    planner::PolicyChoice Choose(const planner::PolicyContext& context) override {
      std::unique_lock<std::mutex> lock(env_->mutex_);
      env_->context_ = &context;
      env_->phase_ = Phase::kWaiting;
      env_->changed_.notify_all();
      env_->changed_.wait(lock, [this] { return env_->answer_.has_value() || env_->stop_; });
      if (env_->stop_) throw Stopped();
      planner::PolicyChoice choice = *env_->answer_;
      env_->answer_.reset();
      return choice;
    }

   private:
    Env* env_;
  };
  struct Stopped {};

  void Run() {
    std::exception_ptr error;
    std::string text;
    try {
      const sim::EpisodeSummary summary =
          tools::RunEpisodeArgs(args_, nullptr, [this](std::function<PolicyExtras()> extras) {
            extras_ = std::move(extras);
            return std::make_unique<Handoff>(this);
          });
      text = sim::ReadTextFile(summary.episode_json);
    } catch (const Stopped&) {
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    error_ = error;
    record_text_ = std::move(text);
    phase_ = Phase::kDone;
    context_ = nullptr;
    changed_.notify_all();
  }

  // Waits for the loop's next question (→ its State) or the end (→ None); rethrows its error.
  py::object Wait() {
    bool waiting = false;
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return phase_ == Phase::kWaiting || phase_ == Phase::kDone; });
      waiting = phase_ == Phase::kWaiting;
      lock.unlock();
      if (!waiting && worker_.joinable()) worker_.join();
    }
    if (waiting) {
      // The loop's thread waits in Handoff::Choose: its context stays valid until answered.
      const std::lock_guard<std::mutex> lock(mutex_);
      return MakeStateObject(*context_, extras_ ? extras_() : PolicyExtras{});
    }
    if (error_) {
      std::exception_ptr error = error_;
      error_ = nullptr;
      std::rethrow_exception(error);
    }
    if (record_.is_none() && !record_text_.empty()) {
      record_ = py::module_::import("json").attr("loads")(record_text_);
    }
    return py::none();
  }

  // Ends a running episode (its thread unwinds without writing) and joins it.
  void Stop() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    if (worker_.joinable()) {
      py::gil_scoped_release release;
      worker_.join();
    }
  }

  tools::EpisodeArgs args_;
  bool needs_gains_;
  OutputDir out_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread worker_;
  Phase phase_ = Phase::kIdle;
  const planner::PolicyContext* context_ = nullptr;
  std::function<PolicyExtras()> extras_;  // reads the episode while its thread waits
  std::optional<planner::PolicyChoice> answer_;
  bool stop_ = false;
  std::exception_ptr error_;
  std::string record_text_;
  py::object record_ = py::none();
  int steps_ = 0;
};

}  // namespace
}  // namespace vantage::python

PYBIND11_MODULE(_vantage, m) {
  using namespace vantage::python;
  m.doc() = "vantage's C++ core: episodes and policies (see the vantage package)";
  RegisterPolicyTypes(m);
  py::object policy_error = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "vantage._vantage.PolicyError",
      "A Python policy failed inside the C++ loop: it raised, or returned no candidate view.",
      PyExc_RuntimeError, nullptr));
  m.attr("PolicyError") = policy_error;
  PolicyErrorType() = policy_error;
  m.def("run_episode", &RunEpisodePython, py::kw_only(), "scene"_a = py::none(),
        "seed"_a = py::none(), "objects"_a = 5, "policy"_a = "greedy", "params"_a = py::none(),
        "out"_a = py::none(), "threads"_a = 2, "visible"_a = py::none(), "graspable"_a = false,
        "db"_a = py::none(), "preset"_a = "pr2", "snapshots"_a = false, "clouds"_a = false,
        "max_observations"_a = 0, "settle_timeout_s"_a = 0.0,
        "ablate"_a = std::vector<std::string>{}, "log"_a = false,
        R"(Runs one closed-loop episode, as `vantage episode` does with the same options, and
returns its record (the content of episode.json) as dicts and lists.

scene: a scene YAML file, or seed: a random clutter scene (objects on the table, visible
"A..B", graspable as in `vantage episode`). policy: "greedy", "bfs", "random",
"py:FILE.py:CLASS", or an object with choose(state) (optionally name, needs_gains).
out: a directory for episode.json (and snapshots, clouds) to stay in; None keeps nothing.
log: print a line per step to stdout. Raises PolicyError when a Python policy fails,
RuntimeError for bad input.)");

  py::class_<Env>(m, "Env", R"(An episode driven one view at a time (Gymnasium-style names).

state = env.reset() builds the world, sweeps and updates the belief until the loop asks for a
view (None when the episode ended first); state, done, info = env.step(view) drives there, sweeps
again and returns the next question (state None and done True at the end); env.result() is then
the episode record. needs_gains: fill state.gains (Δ_f per candidate). Options as run_episode.)")
      .def(py::init([](const py::object& scene, std::optional<long long> seed, int objects,
                       bool needs_gains, const py::object& params, const py::object& out,
                       int threads, std::optional<std::string> visible, bool graspable,
                       const py::object& db, const std::string& preset, bool snapshots, bool clouds,
                       int max_observations, double settle_timeout_s,
                       const std::vector<std::string>& ablate) {
             return std::make_unique<Env>(
                 EpisodeArgsOf("Env", scene, seed, objects, params, threads, visible, graspable, db,
                               preset, snapshots, clouds, max_observations, settle_timeout_s,
                               ablate),
                 needs_gains, out);
           }),
           py::kw_only(), "scene"_a = py::none(), "seed"_a = py::none(), "objects"_a = 5,
           "needs_gains"_a = false, "params"_a = py::none(), "out"_a = py::none(), "threads"_a = 2,
           "visible"_a = py::none(), "graspable"_a = false, "db"_a = py::none(), "preset"_a = "pr2",
           "snapshots"_a = false, "clouds"_a = false, "max_observations"_a = 0,
           "settle_timeout_s"_a = 0.0, "ablate"_a = std::vector<std::string>{})
      .def("reset", &Env::Reset, "Starts the episode: the first State, or None when it ended.")
      .def("step", &Env::Step, "view"_a,
           "Moves to `view` (one of state.candidates, or state.give_up(reason)): (state, done, "
           "info).")
      .def("result", &Env::Result, "The episode record (episode.json's content) once done.")
      .def_property_readonly("done", &Env::Done)
      .def("close", &Env::Close, "Ends a running episode (nothing is written).");
}
