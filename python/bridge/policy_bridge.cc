#include "python/bridge/policy_bridge.h"

#include <pybind11/embed.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "planner/decision/actions.h"
#include "sim/campaign/process.h"

namespace vantage::python {
namespace {

using namespace pybind11::literals;

// The state's value types. Python sees them as vantage.View, vantage.Hypothesis, vantage.State,
// vantage.GiveUp (module-local: each module that registers them has its own).
struct View {
  double base_angle_rad = 0.0;
  double torso_m = 0.0;
};

struct GiveUp {
  std::string reason;
};

struct HypothesisState {
  std::string class_name;
  int class_index = -1;
  int stable_pose = -1;
  int symmetric_pose = 0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0, yaw_rad = 0.0;
  double fitness_m = 0.0;
  double p = 0.0;
  double p_normalised = 0.0;
  py::object X_WO;  // 4×4 numpy array
};

struct State {
  int step = 0;
  std::uint64_t seed = 0;
  View start, current;
  py::list grid, candidates, costs, visited, belief;
  py::object gains = py::none();
  double utility = 0.0;
  py::object scan_points, scan_origins;
  planner::SensorRigParams rig;
};

View ToView(const planner::ViewPose& v) { return View{v.base_angle_rad, v.torso_m}; }

std::string ViewText(double angle_rad, double torso_m) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << "(θ " << angle_rad << ", h " << torso_m << ")";
  return s.str();
}

// A view given back by Python: any object with float base_angle_rad and torso_m.
bool ReadView(const py::handle& object, planner::ViewPose* view) {
  if (!py::hasattr(object, "base_angle_rad") || !py::hasattr(object, "torso_m")) return false;
  const py::object angle = object.attr("base_angle_rad");
  const py::object torso = object.attr("torso_m");
  auto is_real = [](const py::object& o) {
    return !py::isinstance<py::bool_>(o) &&
           (py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o));
  };
  if (!is_real(angle) || !is_real(torso)) return false;
  view->base_angle_rad = angle.cast<double>();
  view->torso_m = torso.cast<double>();
  return true;
}

std::string TypeName(const py::handle& object) {
  return py::str(py::type::of(object).attr("__name__")).cast<std::string>();
}

py::array_t<double> PointsArray(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> array({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto out = array.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 3; ++k) out(static_cast<py::ssize_t>(i), k) = points[i][k];
  }
  return array;
}

py::array_t<double> MatrixArray(const Eigen::Matrix4d& m) {
  py::array_t<double> array({py::ssize_t{4}, py::ssize_t{4}});
  auto out = array.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out(r, c) = m(r, c);
  }
  return array;
}

// "ValueError: message" of the exception being handled, and its formatted traceback.
std::pair<std::string, std::string> DescribeError(py::error_already_set& e) {
  std::string line = py::str(e.type().attr("__name__")).cast<std::string>();
  const std::string message = py::str(e.value()).cast<std::string>();
  if (!message.empty()) line += ": " + message;
  std::string traceback;
  try {
    const py::list parts =
        py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
    for (const py::handle part : parts) traceback += part.cast<std::string>();
  } catch (const py::error_already_set&) {
    traceback.clear();
  }
  // The one-line message keeps to one line (a multi-line message's first line).
  const std::size_t newline = line.find('\n');
  if (newline != std::string::npos) line = line.substr(0, newline);
  return {line, traceback};
}

// Holds a Python object where C++ owns it without the GIL: released under the GIL.
std::shared_ptr<py::object> Hold(py::object object) {
  return std::shared_ptr<py::object>(new py::object(std::move(object)), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
}

State MakeState(const planner::PolicyContext& context, const PolicyExtras& extras) {
  State s;
  s.step = static_cast<int>(context.visited.size()) - 1;
  s.seed = context.params.seed;
  s.start = ToView(context.start);
  s.current = ToView(context.current);
  s.rig = context.params.rig;
  for (const planner::ViewPose& v : context.grid) s.grid.append(py::cast(ToView(v)));
  for (const planner::ViewPose& v : context.visited) s.visited.append(py::cast(ToView(v)));
  for (int index : context.candidates) {
    const planner::ViewPose& v = context.grid[static_cast<std::size_t>(index)];
    s.candidates.append(py::cast(ToView(v)));
    s.costs.append(planner::ActionCost(context.current, v, context.params.cost));
  }
  if (!context.gains.empty()) {
    py::list gains;
    for (const planner::ActionGain& g : context.gains) gains.append(g.gain);
    s.gains = gains;
  }
  s.utility = extras.utility;
  if (extras.belief != nullptr) {
    double mass = 0.0;
    for (const planner::Hypothesis& h : *extras.belief) {
      if (std::isfinite(h.p) && h.p > 0.0) mass += h.p;
    }
    for (const planner::Hypothesis& h : *extras.belief) {
      HypothesisState hs;
      hs.class_name = h.class_name;
      hs.class_index = h.class_index;
      hs.stable_pose = h.stable_pose_index;
      hs.symmetric_pose = h.symmetric_pose_index;
      hs.x_m = h.X_WO.translation().x();
      hs.y_m = h.X_WO.translation().y();
      hs.z_m = h.X_WO.translation().z();
      const Eigen::Matrix3d R = h.X_WO.linear();
      hs.yaw_rad = std::atan2(R(1, 0), R(0, 0));
      hs.fitness_m = h.fitness_m;
      hs.p = h.p;
      hs.p_normalised = mass > 0.0 && h.p > 0.0 ? h.p / mass : 0.0;
      hs.X_WO = MatrixArray(h.X_WO.matrix());
      s.belief.append(py::cast(std::move(hs)));
    }
  }
  const std::vector<Eigen::Vector3d> none;
  s.scan_points = PointsArray(extras.scan != nullptr ? extras.scan->p_W : none);
  s.scan_origins = PointsArray(extras.scan != nullptr ? extras.scan->origin_W : none);
  return s;
}

// `returned`: how the message says where the value came from ("choose() returned").
planner::PolicyChoice ReadChoice(const planner::PolicyContext& context, const py::object& result,
                                 const std::string& where, const std::string& returned,
                                 const std::string& name) {
  planner::PolicyChoice choice;
  if (result.is_none()) {
    throw PolicyError(
        where + returned + " None, not a view (one of state.candidates, or state.give_up(reason))",
        "");
  }
  if (py::isinstance<GiveUp>(result)) {
    choice.reason = "the policy gave up: " + result.cast<const GiveUp&>().reason;
    return choice;
  }
  planner::ViewPose view;
  if (!ReadView(result, &view)) {
    throw PolicyError(where + returned + " a " + TypeName(result) +
                          ", not a view (an object with base_angle_rad and torso_m: one of "
                          "state.candidates)",
                      "");
  }
  for (std::size_t k = 0; k < context.candidates.size(); ++k) {
    const auto index = static_cast<std::size_t>(context.candidates[k]);
    if (planner::SameView(context.grid[index], view)) {
      choice.candidate = static_cast<int>(k);
      choice.reason = "chosen by " + name;
      return choice;
    }
  }
  throw PolicyError(where + returned + " the view " + ViewText(view.base_angle_rad, view.torso_m) +
                        ", which is not one of the " + std::to_string(context.candidates.size()) +
                        " candidate views (observed already, refused, or off the action grid)",
                    "");
}

class PythonPolicy final : public planner::Policy {
 public:
  PythonPolicy(py::object policy, std::function<PolicyExtras()> extras)
      : extras_(std::move(extras)) {
    py::gil_scoped_acquire gil;
    name_ = PolicyName(policy);
    if (!py::hasattr(policy, "choose") || !PyCallable_Check(policy.attr("choose").ptr())) {
      throw std::runtime_error("policy '" + name_ + "' (a " + TypeName(policy) +
                               ") has no choose(state) method");
    }
    if (py::hasattr(policy, "needs_gains")) {
      try {
        needs_gains_ = policy.attr("needs_gains").cast<bool>();
      } catch (const py::cast_error&) {
        throw std::runtime_error("policy '" + name_ + "': needs_gains must be a bool, not a " +
                                 TypeName(policy.attr("needs_gains")));
      }
    }
    policy_ = Hold(std::move(policy));
  }

  std::string name() const override { return name_; }
  bool NeedsGains() const override { return needs_gains_; }

  planner::PolicyChoice Choose(const planner::PolicyContext& context) override {
    const PolicyExtras extras = extras_ ? extras_() : PolicyExtras{};
    const int step = static_cast<int>(context.visited.size()) - 1;
    const std::string where = "policy '" + name_ + "' at step " + std::to_string(step) + ": ";
    py::gil_scoped_acquire gil;
    py::object result;
    try {
      py::object state = MakeStateObject(context, extras);
      result = policy_->attr("choose")(state);
    } catch (py::error_already_set& e) {
      auto [line, traceback] = DescribeError(e);
      throw PolicyError(where + "choose() raised " + line, traceback);
    }
    return ReadChoice(context, result, where, "choose() returned", name_);
  }

 private:
  std::shared_ptr<py::object> policy_;
  std::function<PolicyExtras()> extras_;
  std::string name_;
  bool needs_gains_ = false;
};

}  // namespace

py::object MakeStateObject(const planner::PolicyContext& context, const PolicyExtras& extras) {
  return py::cast(MakeState(context, extras));
}

planner::PolicyChoice ReadPolicyChoice(const planner::PolicyContext& context,
                                       const py::object& value, const std::string& where,
                                       const std::string& returned, const std::string& name) {
  return ReadChoice(context, value, where, returned, name);
}

bool IsPythonPolicySpec(std::string_view policy) { return policy.substr(0, 3) == "py:"; }

PolicySpec ParsePolicySpec(const std::string& text) {
  const std::string form = " (expected py:FILE.py:CLASS)";
  if (!IsPythonPolicySpec(text)) throw std::runtime_error("policy '" + text + "' is not" + form);
  const std::string rest = text.substr(3);
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    throw std::runtime_error("policy '" + text + "': no file and class" + form);
  }
  PolicySpec spec;
  spec.text = text;
  spec.file = rest.substr(0, colon);
  spec.class_name = rest.substr(colon + 1);
  bool identifier =
      !spec.class_name.empty() && !std::isdigit(static_cast<unsigned char>(spec.class_name[0]));
  for (char c : spec.class_name) {
    identifier = identifier && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  }
  if (!identifier) {
    throw std::runtime_error("policy '" + text + "': '" + spec.class_name +
                             "' is not a class name" + form);
  }
  return spec;
}

void EnsureInterpreter() {
  if (Py_IsInitialized() != 0) return;
  // The program keeps its own signal handling (a campaign's workers are killed by signal).
  py::initialize_interpreter(/*init_signal_handlers=*/false);
  py::module_::import("sys").attr("argv") = py::make_tuple("vantage");
  // The state's types, registered by the program's embedded module.
  py::module_::import("_vantage_policy");
  PyEval_SaveThread();  // C++ runs without the GIL; each call into Python takes it
}

void FlushPythonOutput() {
  if (Py_IsInitialized() == 0) return;
  py::gil_scoped_acquire gil;
  for (const char* stream : {"stdout", "stderr"}) {
    try {
      py::module_::import("sys").attr(stream).attr("flush")();
    } catch (const py::error_already_set&) {
      // A closed or replaced stream: nothing to flush.
    }
  }
}

std::string PolicyName(const py::handle& policy) {
  if (py::hasattr(policy, "name")) {
    const py::object name = policy.attr("name");
    if (py::isinstance<py::str>(name) && !name.cast<std::string>().empty()) {
      return name.cast<std::string>();
    }
  }
  return TypeName(policy);
}

py::object LoadPolicyObject(const PolicySpec& spec) {
  const std::string what = "policy '" + spec.text + "': ";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec.file, ec)) {
    throw std::runtime_error(what + "no such file " + spec.file.string());
  }
  const std::filesystem::path file = std::filesystem::absolute(spec.file);
  py::object module;
  try {
    const py::module_ util = py::module_::import("importlib.util");
    const py::module_ sys = py::module_::import("sys");
    // Like `python3 FILE`: the file's folder first on the path, for its own helper modules.
    py::list path = sys.attr("path");
    const py::str folder(file.parent_path().string());
    if (!path.contains(folder)) path.insert(0, folder);
    const std::string name = file.stem().string();
    const py::object module_spec = util.attr("spec_from_file_location")(name, file.string());
    module = util.attr("module_from_spec")(module_spec);
    sys.attr("modules")[py::str(name)] = module;
    module_spec.attr("loader").attr("exec_module")(module);
  } catch (py::error_already_set& e) {
    auto [line, traceback] = DescribeError(e);
    throw PolicyError(what + "importing " + spec.file.string() + " raised " + line, traceback);
  }
  if (!py::hasattr(module, spec.class_name.c_str())) {
    std::string classes;
    const py::dict members = module.attr("__dict__");
    for (const auto& [key, value] : members) {
      if (PyType_Check(value.ptr()) && py::hasattr(value, "choose") &&
          py::str(value.attr("__module__")).cast<std::string>() ==
              py::str(module.attr("__name__")).cast<std::string>()) {
        classes += (classes.empty() ? "" : ", ") + key.cast<std::string>();
      }
    }
    throw std::runtime_error(what + spec.file.string() + " defines no class '" + spec.class_name +
                             "'" + (classes.empty() ? "" : " (policies there: " + classes + ")"));
  }
  const py::object cls = module.attr(spec.class_name.c_str());
  py::object instance;
  try {
    instance = cls();
  } catch (py::error_already_set& e) {
    auto [line, traceback] = DescribeError(e);
    throw PolicyError(what + spec.class_name + "() raised " + line, traceback);
  }
  if (!py::hasattr(instance, "choose") || !PyCallable_Check(instance.attr("choose").ptr())) {
    throw std::runtime_error(what + spec.class_name + " has no choose(state) method");
  }
  return instance;
}

PolicyFactory LoadPythonPolicy(const std::string& text) {
  const PolicySpec spec = ParsePolicySpec(text);
  EnsureInterpreter();
  py::gil_scoped_acquire gil;
  py::object first = LoadPolicyObject(spec);
  MakePythonPolicy(first);  // checks choose and needs_gains now, before any episode
  struct Held {
    std::shared_ptr<py::object> first, cls;
    bool used = false;
  };
  auto held = std::make_shared<Held>();
  held->cls = Hold(py::type::of(first));
  held->first = Hold(std::move(first));
  return [held, spec](std::function<PolicyExtras()> extras) -> std::unique_ptr<planner::Policy> {
    py::gil_scoped_acquire acquire;
    py::object instance;
    if (!held->used) {
      held->used = true;
      instance = std::move(*held->first);
    } else {
      try {
        instance = (*held->cls)();
      } catch (py::error_already_set& e) {
        auto [line, traceback] = DescribeError(e);
        throw PolicyError("policy '" + spec.text + "': " + spec.class_name + "() raised " + line,
                          traceback);
      }
    }
    return MakePythonPolicy(std::move(instance), std::move(extras));
  };
}

std::string CheckPythonPolicy(const std::string& text) {
  const PolicySpec spec = ParsePolicySpec(text);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec.file, ec)) {
    throw std::runtime_error("policy '" + spec.text + "': no such file " + spec.file.string());
  }
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  // The child's last line says how it went: "ok NAME", else the error (after any traceback).
  sim::ChildOptions child;
  child.output_fd = fds[1];
  pid_t pid = -1;
  try {
    pid = sim::StartChild(child, [&text] {
      int code = 0;
      std::string last;
      try {
        const std::unique_ptr<planner::Policy> policy = LoadPythonPolicy(text)({});
        last = "ok " + policy->name();
      } catch (const PolicyError& e) {
        if (!e.traceback().empty()) std::fputs(e.traceback().c_str(), stdout);
        last = std::string("error ") + e.what();
        code = 1;
      } catch (const std::exception& e) {
        last = std::string("error ") + e.what();
        code = 1;
      }
      FlushPythonOutput();
      std::printf("\n%s\n", last.c_str());
      return code;
    });
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw;
  }
  ::close(fds[1]);
  std::string output;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  while (!output.empty() && output.back() == '\n') output.pop_back();
  const std::size_t cut = output.rfind('\n');
  const std::string last = cut == std::string::npos ? output : output.substr(cut + 1);
  const std::string before = cut == std::string::npos ? "" : output.substr(0, cut + 1);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && last.rfind("ok ", 0) == 0) {
    return last.substr(3);
  }
  if (last.rfind("error ", 0) == 0) throw PolicyError(last.substr(6), before);
  throw PolicyError(
      "policy '" + spec.text + "': checking it in a child process failed (" +
          (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                               : "exit status " + std::to_string(WEXITSTATUS(status))) +
          ")",
      output);
}

std::unique_ptr<planner::Policy> MakePythonPolicy(py::object policy,
                                                  std::function<PolicyExtras()> extras) {
  return std::make_unique<PythonPolicy>(std::move(policy), std::move(extras));
}

void RegisterPolicyTypes(py::module_& m) {
  py::class_<View>(m, "View", py::module_local(),
                   "A view pose: the base angle about the table centre (rad) and the torso "
                   "height (m).")
      .def(py::init<double, double>(), "base_angle_rad"_a, "torso_m"_a)
      .def_readonly("base_angle_rad", &View::base_angle_rad)
      .def_readonly("torso_m", &View::torso_m)
      .def("__eq__",
           [](const View& a, const py::object& b) {
             planner::ViewPose other;
             return ReadView(b, &other) &&
                    planner::SameView(planner::ViewPose{a.base_angle_rad, a.torso_m}, other);
           })
      .def("__repr__", [](const View& v) {
        std::ostringstream s;
        s << std::setprecision(17) << "View(base_angle_rad=" << v.base_angle_rad
          << ", torso_m=" << v.torso_m << ")";
        return s.str();
      });
  py::class_<GiveUp>(m, "GiveUp", py::module_local(),
                     "What a policy returns to stop looking: the episode gives up with this "
                     "reason.")
      .def(py::init<std::string>(), "reason"_a)
      .def_readonly("reason", &GiveUp::reason)
      .def("__repr__", [](const GiveUp& g) { return "GiveUp(" + g.reason + ")"; });
  py::class_<HypothesisState>(m, "Hypothesis", py::module_local(),
                              "One hypothesis of the belief: a class and a pose on the table, "
                              "and its probability.")
      .def_readonly("class_name", &HypothesisState::class_name)
      .def_readonly("class_index", &HypothesisState::class_index)
      .def_readonly("stable_pose", &HypothesisState::stable_pose)
      .def_readonly("symmetric_pose", &HypothesisState::symmetric_pose)
      .def_readonly("x_m", &HypothesisState::x_m)
      .def_readonly("y_m", &HypothesisState::y_m)
      .def_readonly("z_m", &HypothesisState::z_m)
      .def_readonly("yaw_rad", &HypothesisState::yaw_rad)
      .def_readonly("fitness_m", &HypothesisState::fitness_m)
      .def_readonly("p", &HypothesisState::p)
      .def_readonly("p_normalised", &HypothesisState::p_normalised)
      .def_readonly("X_WO", &HypothesisState::X_WO)
      .def("__repr__", [](const HypothesisState& h) {
        std::ostringstream s;
        s << std::setprecision(6) << "Hypothesis(" << h.class_name << ", x=" << h.x_m
          << ", y=" << h.y_m << ", yaw=" << h.yaw_rad << ", p=" << h.p << ")";
        return s.str();
      });
  py::class_<State>(m, "State", py::module_local(),
                    "What a policy may use at one step (never the simulator's ground truth).")
      .def_readonly("step", &State::step)
      .def_readonly("seed", &State::seed)
      .def_readonly("start", &State::start)
      .def_readonly("current", &State::current)
      .def_readonly("grid", &State::grid)
      .def_readonly("candidates", &State::candidates)
      .def_readonly("costs", &State::costs)
      .def_readonly("gains", &State::gains)
      .def_readonly("visited", &State::visited)
      .def_readonly("belief", &State::belief)
      .def_readonly("utility", &State::utility)
      .def_readonly("scan_points", &State::scan_points)
      .def_readonly("scan_origins", &State::scan_origins)
      .def(
          "sensor_origin",
          [](const State& s, const py::object& view) {
            planner::ViewPose v;
            if (!ReadView(view, &v)) {
              throw py::type_error("sensor_origin: expected a view, not a " + TypeName(view));
            }
            const Eigen::Vector3d p = planner::SensorOrigin(v, s.rig);
            return py::make_tuple(p.x(), p.y(), p.z());
          },
          "view"_a, "The laser's origin in the world frame (m) when the robot stands at `view`.")
      .def(
          "give_up", [](const State&, std::string reason) { return GiveUp{std::move(reason)}; },
          "reason"_a = "nothing worth observing",
          "A GiveUp to return from choose(): the episode stops looking.")
      .def("__repr__", [](const State& s) {
        return "State(step=" + std::to_string(s.step) +
               ", candidates=" + std::to_string(py::len(s.candidates)) +
               ", hypotheses=" + std::to_string(py::len(s.belief)) + ")";
      });
}

}  // namespace vantage::python
