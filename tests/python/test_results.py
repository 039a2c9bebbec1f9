"""vantage.load_campaign on a campaign directory written here (the real campaigns of
test_campaign.py read it too): rows, a torn last line, the summary, episode records, pandas."""

import json
import os
import sys
import types

import pytest

import vantage


def write_campaign(root, rows, torn=None, summary=True):
    os.makedirs(os.path.join(root, "episodes", "seed-1-greedy"))
    with open(os.path.join(root, "campaign.json"), "w") as f:
        json.dump({"schema": "vantage.campaign/1", "seeds": [1, 2], "policies": ["greedy", "bfs"]}, f)
    with open(os.path.join(root, "results.jsonl"), "w") as f:
        for row in rows:
            f.write(json.dumps(row) + "\n")
        f.write("not json\n")
        if torn:
            f.write(torn)  # no newline: a line a killed run left half-written
    if summary:
        with open(os.path.join(root, "summary.json"), "w") as f:
            json.dump({"policies": {"greedy": {"episodes": 1}}}, f)
    with open(os.path.join(root, "episodes", "seed-1-greedy", "episode.json"), "w") as f:
        json.dump({"schema": "vantage.episode/1", "inputs": {"seed": 1}}, f)
    with open(os.path.join(root, "runs.jsonl"), "w") as f:
        f.write(json.dumps({"ran": 2, "wall_s": 3.5, "jobs": 2}) + "\n")


ROWS = [
    {"seed": 1, "policy": "greedy", "result": "success", "cost": 1.5},
    {"seed": 1, "policy": "bfs", "result": "error", "reason": "worker exited with status 1"},
]


def test_rows_summary_runs_and_episodes(tmp_path):
    write_campaign(tmp_path, ROWS, torn='{"seed": 2, "policy": "greedy"')
    c = vantage.load_campaign(tmp_path)
    assert c.rows == ROWS  # the unparsable line and the torn one are skipped
    assert c.policies == ["greedy", "bfs"]
    assert c.summary == {"policies": {"greedy": {"episodes": 1}}}
    assert c.runs == [{"ran": 2, "wall_s": 3.5, "jobs": 2}]
    assert c.episode(1, "greedy")["inputs"]["seed"] == 1
    with pytest.raises(FileNotFoundError, match="worker exited with status 1"):
        c.episode(1, "bfs")  # a result without a record says why
    with pytest.raises(KeyError):
        c.episode(2, "greedy")
    pairs = list(c.episodes())
    assert [row["policy"] for row, _ in pairs] == ["greedy", "bfs"]
    assert pairs[0][1]["schema"] == "vantage.episode/1" and pairs[1][1] is None


def test_no_summary_yet(tmp_path):
    write_campaign(tmp_path, ROWS, summary=False)
    assert vantage.load_campaign(str(tmp_path)).summary is None


def test_not_a_campaign(tmp_path):
    with pytest.raises(FileNotFoundError, match="no campaign.json"):
        vantage.load_campaign(tmp_path)


def test_bad_spec_names_the_file(tmp_path):
    write_campaign(tmp_path, ROWS)
    (tmp_path / "campaign.json").write_text("{")
    with pytest.raises(ValueError, match="campaign.json"):
        vantage.load_campaign(tmp_path)


def test_frame_without_pandas(tmp_path, monkeypatch):
    write_campaign(tmp_path, ROWS)
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    assert vantage.load_campaign(tmp_path).frame is None


def test_frame_with_pandas(tmp_path, monkeypatch):
    write_campaign(tmp_path, ROWS)
    fake = types.ModuleType("pandas")
    fake.DataFrame = lambda rows: ("DataFrame", list(rows))
    monkeypatch.setitem(sys.modules, "pandas", fake)
    assert vantage.load_campaign(tmp_path).frame == ("DataFrame", ROWS)
