"""vantage.Env: driven step by step with the greedy rule it reproduces the greedy episode; a
wrong view raises and the episode waits for a right one; the order of calls is enforced."""

import sys

import pytest

import vantage
from conftest import POLICIES, without_timings

sys.path.insert(0, POLICIES)
import py_greedy  # noqa: E402

SEED = dict(seed=3, objects=4, max_observations=3)


def drive(env, policy):
    state = env.reset()
    done = state is None
    steps = 0
    while not done:
        state, done, info = env.step(policy.choose(state))
        steps += 1
        assert info["step"] == steps
    return env.result(), steps


def comparable(record):
    record = without_timings(record)
    record["inputs"].pop("policy")
    for step in record["steps"]:
        step.pop("policy_reason")
    return record


def test_greedy_step_by_step_is_the_greedy_episode():
    env = vantage.Env(needs_gains=True, **SEED)
    record, steps = drive(env, py_greedy.PyGreedy())
    assert env.done
    assert record["inputs"]["policy"] == "env"
    greedy = vantage.run_episode(policy="greedy", **SEED)
    assert comparable(record) == comparable(greedy)
    assert steps == len(greedy["steps"]) - 1 or greedy["steps"][-1]["decision"] == "move_to"


def test_gains_only_when_asked():
    env = vantage.Env(**SEED)
    state = env.reset()
    assert state.gains is None and len(state.candidates) > 0
    env.close()


def test_a_wrong_view_raises_and_the_episode_goes_on():
    env = vantage.Env(**dict(SEED, max_observations=2))
    state = env.reset()
    with pytest.raises(ValueError, match=r"Env.step at step 0: got the view .* not one of the"):
        env.step(state.current)
    with pytest.raises(ValueError, match="got None, not a view"):
        env.step(None)
    with pytest.raises(ValueError, match="got a str, not a view"):
        env.step("left")
    state, done, info = env.step(state.candidates[0])
    assert not done or info["outcome"]
    while not done:
        state, done, info = env.step(state.candidates[0])
    assert env.result()["totals"]["observations"] <= 2


def test_give_up_and_the_order_of_calls():
    env = vantage.Env(**SEED)
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(vantage.View(0.0, 0.0))
    state = env.reset()
    start = state.current
    with pytest.raises(RuntimeError, match="not over yet"):
        env.result()
    state, done, info = env.step(state.give_up("enough"))
    assert state is None and done and info["outcome"] == "gave_up"
    assert "enough" in env.result()["result"]["reason"]
    with pytest.raises(RuntimeError, match="the episode is over"):
        env.step(vantage.View(0.0, 0.0))
    # reset() starts the same episode again.
    again = env.reset()
    assert again.current == start and again.step == 0
    env.close()


def test_close_mid_episode_writes_nothing(tmp_path):
    env = vantage.Env(out=tmp_path, **SEED)
    env.reset()
    env.close()
    assert env.done
    with pytest.raises(RuntimeError, match="closed before it ended"):
        env.result()
    assert not (tmp_path / "episode.json").exists()
