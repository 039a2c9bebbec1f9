"""`vantage campaign` with Python policies: forked workers call the embedded interpreter, results
and summaries name the policy, a policy that raises fails its episode with the traceback in
worker.log, one that sleeps past --episode-timeout is killed, a missing file or class stops the
campaign before any episode; the examples each run in a small campaign; same seed, same record
on 1 and 2 threads."""

import json
import os

import pytest

import vantage
from conftest import EXAMPLES, POLICIES, read_json, run_cli, without_timings

UNSEEN_ARC = f"py:{EXAMPLES}/unseen_arc.py:UnseenArc"
BELIEF_GAIN = f"py:{EXAMPLES}/belief_gain.py:BeliefGainPerCost"


def campaign(out, policies, seeds="0..1", *extra):
    """A small campaign: 4 objects, at most 3 observations per episode, 2 workers."""
    return run_cli(
        "campaign", "--seeds", seeds, "--policies", ",".join(policies), "--objects", "4..4",
        "--jobs", 2, "--out", out, "--progress-every", 0,
        "--episode-arg=--max-observations", "--episode-arg=3", *extra,
    )


def test_examples_in_a_campaign(tmp_path):
    out = tmp_path / "c"
    status, output = campaign(out, ["greedy", UNSEEN_ARC, BELIEF_GAIN])
    assert status == 0, output
    c = vantage.load_campaign(out)
    assert c.policies == ["greedy", "unseen_arc", "belief_gain"]
    assert sorted((r["seed"], r["policy"]) for r in c.rows) == sorted(
        (s, p) for s in (0, 1) for p in ("greedy", "unseen_arc", "belief_gain")
    )
    for row in c.rows:
        assert row["result"] not in ("error", "timeout"), row
        assert c.episode(row["seed"], row["policy"])["inputs"]["policy"] == row["policy"]
    assert set(c.summary["policies"]) == {"greedy", "unseen_arc", "belief_gain"}
    assert "| unseen_arc |" in (out / "summary.md").read_text()
    assert c.spec["policy_sources"] == {"unseen_arc": UNSEEN_ARC, "belief_gain": BELIEF_GAIN}
    # Resuming with the same policies finds everything done.
    status, output = campaign(out, ["greedy", UNSEEN_ARC, BELIEF_GAIN], "0..1", "--resume")
    assert status == 0 and "0 ran, 6 already done" in output, output


def test_a_policy_that_raises_and_one_that_sleeps(tmp_path):
    out = tmp_path / "c"
    raises = f"py:{POLICIES}/misbehaving.py:RaisesOnSeed1"
    sleeps = f"py:{POLICIES}/misbehaving.py:SleepsOnSeed1"
    # Long enough for an episode on a busy machine; the sleeping one sleeps an hour.
    status, output = campaign(out, [raises, sleeps], "0..1", "--episode-timeout", 60)
    assert status == 0, output
    rows = {(r["seed"], r["policy"]): r for r in vantage.load_campaign(out).rows}
    assert len(rows) == 4
    failed = rows[(1, "raises_on_seed_1")]
    assert failed["result"] == "error"
    assert failed["reason"] == (
        "worker exited with status 1: vantage: error: policy 'raises_on_seed_1' at step 0: "
        "choose() raised ValueError: boom at step 0 of seed 1"
    )
    log = (out / "episodes" / "seed-1-raises_on_seed_1" / "worker.log").read_text()
    assert "Traceback (most recent call last)" in log and "misbehaving.py" in log, log
    assert rows[(1, "sleeps_on_seed_1")]["result"] == "timeout"
    for key in [(0, "raises_on_seed_1"), (0, "sleeps_on_seed_1")]:
        assert rows[key]["result"] not in ("error", "timeout"), rows[key]


@pytest.mark.parametrize(
    "spec, message",
    [
        ("py:{tmp}/absent.py:P", "policy 'py:{tmp}/absent.py:P': no such file {tmp}/absent.py"),
        (f"py:{POLICIES}/misbehaving.py:Absent", "defines no class 'Absent'"),
        (f"py:{POLICIES}/misbehaving.py:RaisesInInit", "RaisesInInit() raised RuntimeError: cannot construct"),
        ("py:{tmp}/syntax.py:P", "importing {tmp}/syntax.py raised SyntaxError"),
        ("py:nofile", "expected py:FILE.py:CLASS"),
    ],
)
def test_a_bad_py_policy_stops_the_campaign_first(tmp_path, spec, message):
    (tmp_path / "syntax.py").write_text("class P:\n    def choose(self, state)\n")
    spec = spec.format(tmp=tmp_path)
    out = tmp_path / "c"
    status, output = campaign(out, ["greedy", spec])
    assert status == 1, output
    last = output.rstrip().splitlines()[-1]
    assert last.startswith("vantage: error: ") and message.format(tmp=tmp_path) in last, output
    assert not (out / "campaign.json").exists()


def test_a_name_that_cannot_be_used(tmp_path):
    (tmp_path / "named.py").write_text(
        "class Greedy:\n    name = 'greedy'\n    def choose(self, s):\n        return s.candidates[0]\n"
        "class Slash:\n    name = 'a/b'\n    def choose(self, s):\n        return s.candidates[0]\n"
    )
    for cls, message in [("Greedy", "like the built-in one"), ("Slash", "cannot name a directory")]:
        status, output = campaign(tmp_path / cls, [f"py:{tmp_path}/named.py:{cls}"])
        assert status == 1 and message in output, output


def test_same_policy_and_seed_same_record_on_1_and_2_threads(tmp_path):
    records = []
    for threads in (1, 2):
        out = tmp_path / f"t{threads}"
        status, output = run_cli(
            "episode", "--seed", 2, "--objects", 5, "--policy", BELIEF_GAIN,
            "--threads", threads, "--out", out,
        )
        assert status == 0, output
        records.append(read_json(out / "episode.json"))
    assert records[0]["timings"]["threads"] == 1 and records[1]["timings"]["threads"] == 2
    assert without_timings(records[0]) == without_timings(records[1])
