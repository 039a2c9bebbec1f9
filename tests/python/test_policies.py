"""Python policies inside the C++ loop (run_episode(policy=obj) and `py:FILE:CLASS`): the greedy
written in Python takes the C++ greedy's views; what a policy sees; bad views and exceptions
fail the episode with a clear reason; name and needs_gains."""

import os

import pytest

import vantage
from conftest import POLICIES, run_cli, without_timings

import sys

sys.path.insert(0, POLICIES)
import misbehaving  # noqa: E402
import py_greedy  # noqa: E402

SEED = dict(seed=3, objects=4, max_observations=3)


def views(record):
    return [(s["view"], s.get("move", {}).get("to"), s["decision"]) for s in record["steps"]]


def test_python_greedy_takes_the_cpp_greedys_views():
    cpp = vantage.run_episode(policy="greedy", **SEED)
    py = vantage.run_episode(policy=py_greedy.PyGreedy(), **SEED)
    assert py["inputs"]["policy"] == "py_greedy"
    assert views(py) == views(cpp)
    assert py["result"] == cpp["result"] and py["totals"] == cpp["totals"]
    # Apart from the name and the reasons the policies give, the records are the same.
    for record in (py, cpp):
        record["inputs"].pop("policy")
        for s in record["steps"]:
            s.pop("policy_reason")
    assert without_timings(py) == without_timings(cpp)


def test_py_spec_equals_the_object():
    spec = f"py:{POLICIES}/py_greedy.py:PyGreedy"
    by_spec = vantage.run_episode(policy=spec, **SEED)
    by_object = vantage.run_episode(policy=py_greedy.PyGreedy(), **SEED)
    assert without_timings(by_spec) == without_timings(by_object)


class Recorder:
    """The first candidate; keeps every state it saw."""

    def __init__(self, needs_gains):
        self.needs_gains = needs_gains
        self.states = []

    def choose(self, state):
        self.states.append(state)
        return state.candidates[0]


@pytest.mark.parametrize("needs_gains", [False, True])
def test_what_a_policy_sees(needs_gains):
    policy = Recorder(needs_gains)
    record = vantage.run_episode(policy=policy, **SEED)
    assert record["inputs"]["policy"] == "Recorder"  # no name: the class name
    assert len(policy.states) == len([s for s in record["steps"] if s["decision"] == "move_to"])
    for k, state in enumerate(policy.states):
        step = record["steps"][k]
        assert state.step == k
        assert state.seed == 3
        assert (state.current.base_angle_rad, state.current.torso_m) == (
            step["view"]["base_angle_rad"],
            step["view"]["torso_m"],
        )
        assert len(state.visited) == k + 1 and state.visited[-1] == state.current
        assert len(state.candidates) == len(state.costs) == len(step["actions"])
        assert [c for c in state.costs] == [a["cost"] for a in step["actions"]]
        assert all(v not in state.candidates for v in state.visited)
        if needs_gains:
            assert state.gains == [a["delta_f"] for a in step["actions"]]
        else:
            assert state.gains is None
        assert len(state.grid) >= len(state.candidates)
        assert len(state.sensor_origin(state.current)) == 3
        # The belief after this step's update, as the record has it.
        assert len(state.belief) == len(step["hypotheses"]) > 0
        for h, r in zip(state.belief, step["hypotheses"]):
            assert (h.class_name, h.stable_pose, h.symmetric_pose) == (
                r["class"], r["stable_pose"], r["symmetric_pose"]
            )
            assert h.p == r["p"]
            assert h.p_normalised == pytest.approx(r["p_normalised"], abs=1e-12)
            assert (h.x_m, h.y_m) == pytest.approx((r["pose"]["x"], r["pose"]["y"]), abs=1e-12)
            assert h.X_WO.shape == (4, 4)
        assert state.utility == step["f"]
        # The latest scan: N points with their sensor origins.
        n = step["scan"]["points"]
        assert state.scan_points.shape == state.scan_origins.shape == (n, 3) and n > 0
    assert not any(hasattr(policy.states[0], name) for name in ("truth", "X_WO", "objects", "target"))


def test_give_up_ends_the_episode():
    class GivesUp:
        def choose(self, state):
            return state.give_up("seen enough")

    record = vantage.run_episode(policy=GivesUp(), **SEED)
    assert record["result"]["outcome"] == "gave_up"
    assert "seen enough" in record["result"]["reason"]
    assert len(record["steps"]) == 1


@pytest.mark.parametrize(
    "policy, match",
    [
        (misbehaving.ReturnsNone(), r"at step 0: choose\(\) returned None, not a view"),
        (misbehaving.ReturnsInt(), r"choose\(\) returned a int, not a view"),
        (misbehaving.ReturnsVisited(), r"returned the view \(θ [-0-9.]+, h [0-9.]+\), which is not one of the \d+ candidate views"),
    ],
)
def test_bad_views_fail_the_episode(policy, match):
    with pytest.raises(vantage.PolicyError, match=match):
        vantage.run_episode(policy=policy, **SEED)


def test_an_exception_reaches_the_caller_with_its_traceback():
    class Raises:
        name = "raiser"

        def choose(self, state):
            return {}["missing"]

    with pytest.raises(vantage.PolicyError) as info:
        vantage.run_episode(policy=Raises(), **SEED)
    text = str(info.value)
    assert text.startswith("policy 'raiser' at step 0: choose() raised KeyError: 'missing'")
    assert "Traceback (most recent call last)" in text and "test_policies.py" in text


@pytest.mark.parametrize(
    "policy, match",
    [
        (object(), "has no choose"),
        (misbehaving.Uncallable(), "has no choose"),
        (misbehaving.NeedsGainsNotBool(), "needs_gains must be a bool"),
    ],
)
def test_objects_that_are_not_policies(policy, match):
    with pytest.raises(RuntimeError, match=match):
        vantage.run_episode(policy=policy, **SEED)


def test_cli_py_policy_errors_before_any_episode(tmp_path):
    for spec, message in [
        (f"py:{tmp_path}/absent.py:P", f"no such file {tmp_path}/absent.py"),
        (f"py:{POLICIES}/misbehaving.py:Absent", "misbehaving.py defines no class 'Absent' (policies there: First, RaisesOnSeed1,"),
        (f"py:{POLICIES}/misbehaving.py:RaisesInInit", "RaisesInInit() raised RuntimeError: cannot construct"),
    ]:
        out = tmp_path / "out"
        status, output = run_cli("episode", "--seed", 1, "--policy", spec, "--out", out)
        assert status == 1, output
        last = output.rstrip().splitlines()[-1]
        assert last.startswith(f"vantage: error: policy '{spec}': ") and message in last, output
        assert "step 0" not in output  # no episode started
        assert not out.exists()


def test_cli_episode_with_a_py_policy_equals_run_episode(tmp_path):
    spec = f"py:{POLICIES}/py_greedy.py:PyGreedy"
    status, output = run_cli(
        "episode", "--seed", 3, "--objects", 4, "--max-observations", 3, "--policy", spec,
        "--out", tmp_path,
    )
    assert status == 0, output
    import json

    cli = json.load(open(tmp_path / "episode.json"))
    assert without_timings(cli) == without_timings(vantage.run_episode(policy=spec, **SEED))
