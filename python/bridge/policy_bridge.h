#pragma once
/// @file
/// Python policies inside the C++ loop. A policy is any Python object with
/// `choose(state) -> view` (optionally `name` and `needs_gains`); PythonPolicy adapts it to
/// planner::Policy, so a recognizer calls it like greedy or BFS. The state it sees is what a
/// policy may use (candidate views and their costs, Δ_f when asked for, the views observed, the
/// belief, the latest scan), never the simulator's ground truth. What it returns must be one of
/// the candidate views, or `state.give_up(reason)`; anything else fails the episode with a
/// PolicyError naming the policy, the step and what was wrong.
///
/// The same code serves the Python package (an extension module: Python is running) and the
/// `vantage` program (`--policy py:FILE.py:CLASS`: it starts an embedded interpreter). Every
/// function here takes the GIL itself when it needs it; C++ callers never hold it.

#include <pybind11/pybind11.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/scan.h"
#include "planner/decision/policy.h"
#include "python/bridge/python_policy.h"

namespace vantage::python {

namespace py = pybind11;

/// Starts the embedded interpreter when the process has none (the `vantage` program) and
/// releases the GIL; a no-op inside Python.
void EnsureInterpreter();

/// The name of a policy object: its `name` attribute when a non-empty str, else its class name.
/// Caller holds the GIL.
std::string PolicyName(const py::handle& policy);

/// Imports spec.file as a module and constructs spec.class_name() once, checking it has a
/// callable `choose`. Caller holds the GIL.
/// @throws std::runtime_error naming the file, the class and what is wrong (no such file, the
///         import raised (with its traceback), no such class, no choose method).
py::object LoadPolicyObject(const PolicySpec& spec);

/// planner::Policy over a Python object (kept alive by the returned policy; caller holds the
/// GIL). `extras`, when set, is called at each choice for what PolicyContext does not carry.
/// @throws std::runtime_error when the object has no callable choose, or a non-bool needs_gains.
std::unique_ptr<planner::Policy> MakePythonPolicy(py::object policy,
                                                  std::function<PolicyExtras()> extras = {});

/// The State a policy sees (caller holds the GIL; the context must outlive the call only).
py::object MakeStateObject(const planner::PolicyContext& context, const PolicyExtras& extras);

/// The choice `value` stands for: a GiveUp (candidate −1), or the candidate whose view equals
/// it. Caller holds the GIL. @throws PolicyError "WHERE RETURNED None, not a view ..." for None,
/// a non-view or a view that is not a candidate.
planner::PolicyChoice ReadPolicyChoice(const planner::PolicyContext& context,
                                       const py::object& value, const std::string& where,
                                       const std::string& returned, const std::string& name);

/// Registers the state's types (View, Hypothesis, State, GiveUp) in `m`, module-local so that
/// the package and an embedded interpreter can each hold their own.
void RegisterPolicyTypes(py::module_& m);

}  // namespace vantage::python
