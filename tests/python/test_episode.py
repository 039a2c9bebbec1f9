"""vantage.run_episode: the record equals `vantage episode`'s for the same options, out= keeps
the files and None keeps none, bad input fails before anything runs, the GIL is free meanwhile."""

import os
import threading
import time

import pytest

import vantage
from conftest import POLICIES, SOURCE_DIR, read_json, run_cli, without_timings

SCENE = os.path.join(SOURCE_DIR, "assets", "scenes", "paper_scene_1.yaml")


def test_seed_episode_equals_the_cli(tmp_path):
    record = vantage.run_episode(
        seed=3, objects=4, policy="bfs", max_observations=3, out=tmp_path / "py", threads=2
    )
    status, output = run_cli(
        "episode", "--seed", 3, "--objects", 4, "--policy", "bfs", "--max-observations", 3,
        "--out", tmp_path / "cli",
    )
    assert status == 0, output
    cli = read_json(tmp_path / "cli" / "episode.json")
    assert without_timings(record) == without_timings(cli)
    # The returned record is the file written to out.
    assert record == read_json(tmp_path / "py" / "episode.json")
    assert record["schema"] == "vantage.episode/3"
    assert record["inputs"]["policy"] == "bfs" and record["inputs"]["seed"] == 3


def test_scene_file_episode_equals_the_cli(tmp_path):
    record = vantage.run_episode(scene=SCENE, policy="greedy", threads=2)
    status, output = run_cli("episode", "--scene", SCENE, "--policy", "greedy", "--out", tmp_path)
    assert status == 0, output
    assert without_timings(record) == without_timings(read_json(tmp_path / "episode.json"))
    assert record["inputs"]["scene"] == "paper_scene_1"


def test_out_none_keeps_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    record = vantage.run_episode(seed=5, objects=3, policy="bfs", max_observations=2)
    assert record["totals"]["observations"] <= 2
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        ({}, ValueError, "scene=PATH or seed=N"),
        ({"seed": 1, "scene": SCENE}, ValueError, "scene=PATH or seed=N"),
        ({"seed": -2}, ValueError, "seed must be"),
        ({"seed": 1, "threads": 0}, ValueError, "threads must be at least 1"),
        ({"seed": 1, "policy": "nope"}, RuntimeError, "unknown policy 'nope'"),
        ({"seed": 1, "policy": "py:/no/such/file.py:P"}, RuntimeError, "no such file /no/such/file.py"),
        ({"seed": 1, "policy": f"py:{POLICIES}/misbehaving.py:Absent"}, RuntimeError, "defines no class 'Absent'"),
        ({"seed": 1, "policy": "py:nofile"}, RuntimeError, "expected py:FILE.py:CLASS"),
        ({"seed": 1, "params": "/no/such/params.yaml"}, RuntimeError, "/no/such/params.yaml: params file"),
        ({"seed": 1, "objects": 0}, ValueError, "--objects: 0 is not a finite number in"),
        ({"seed": 1, "max_observations": 5000}, ValueError, "--max-observations: 5000"),
        ({"scene": "/no/such/scene.yaml"}, RuntimeError, "/no/such/scene.yaml"),
        ({"seed": 1, "ablate": ["nope"]}, RuntimeError, "unknown ablation 'nope'"),
        ({"seed": 1, "out": 3}, TypeError, "out: expected a path"),
    ],
)
def test_bad_input(kwargs, error, match, tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    with pytest.raises(error, match=match):
        vantage.run_episode(**kwargs)
    assert os.listdir(tmp_path) == []  # nothing half-written


def test_gil_is_released_while_the_episode_runs():
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    try:
        t0 = time.monotonic()
        vantage.run_episode(seed=3, objects=4, policy="bfs", max_observations=2, threads=1)
        elapsed = time.monotonic() - t0
    finally:
        done.set()
        ticker.join()
    # A held GIL would stall the ticker for the whole episode (about a second or more): it would
    # tick a few times at most. Released, it ticks about every millisecond.
    assert elapsed > 0.2
    assert len(ticks) > 0.2 * elapsed / 0.001, (len(ticks), elapsed)
