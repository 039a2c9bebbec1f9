#!/usr/bin/python3
"""tools/results.py at tiny sizes: the page it writes has the header and the three sections.

  results_test.py SOURCE_DIR BUILD_DIR

One suite (visible) on one seed with one observation per episode, paper scene 4 with one
observation, the pose benchmark only; then checks the header (date, commit, CPU model and cores,
load average before and after), the suite table (both policies, an interval), the paper-scene
row, the benchmark rows, and that a bad request writes nothing.
"""
import os
import re
import subprocess
import sys
import tempfile

failures = 0


def check(name, ok, detail=""):
    global failures
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else f": {detail}"))
    failures += 0 if ok else 1


def main():
    source, build = sys.argv[1], sys.argv[2]
    script = os.path.join(source, "tools", "results.py")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "results.md")
        done = subprocess.run(
            ["/usr/bin/python3", script, "--build", build, "--out", out, "--work",
             os.path.join(tmp, "work"), "--suites", "visible", "--seeds", "0..0", "--scenes", "4",
             "--bench", "pose_bench", "--episode-arg=--max-observations=1", "--jobs", "2"],
            capture_output=True, text=True)
        check("results.py exits 0", done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:])
        page = open(out).read() if os.path.exists(out) else ""
        rows = dict(re.findall(r"^\| ([a-z ,()0-9]+) \| (.*) \|$", page, re.M))
        check("the header has the date", re.search(r"\d{4}-\d\d-\d\d \d\d:\d\d UTC",
                                                   rows.get("date", "")), rows.get("date"))
        check("the header has the commit", re.match(r"[0-9a-f]{7,}", rows.get("commit", "")),
              rows.get("commit"))
        check("the header has the CPU model and the cores",
              re.search(r".+, \d+ cores \(\d+ usable\)", rows.get("machine", "")),
              rows.get("machine"))
        check("the header has the load average before and after",
              re.search(r"before [\d.]+ [\d.]+ [\d.]+; after [\d.]+ [\d.]+ [\d.]+",
                        rows.get("load average (1, 5, 15 min)", "")), page[:800])
        check("the suite table has both policies with intervals",
              re.search(r"^\| greedy \| 1 \| [01] \(\d\.\d\d\) \| \[\d\.\d\d, \d\.\d\d\] \|", page, re.M)
              and re.search(r"^\| bfs \| 1 \|", page, re.M), page)
        check("the suite has the truth probe per policy",
              re.search(r"^\| greedy \| \d+ \| (\d+\.\d %|–) \| (\d+\.\d %|–) \|", page, re.M)
              and "free space veto" in page, page)
        check("the suite says how it was run",
              "--visible 0.9..1 --graspable" in page or "--suite visible" in page, page)
        check("the paper scene row", re.search(r"^\| paper_scene_4 \| \w+, 1 observations", page,
                                               re.M), page)
        check("the benchmark rows", re.search(r"^\| pose_bench \| `BM_\w+", page, re.M)
              and "error:" not in page, page)
        bad = os.path.join(tmp, "bad.md")
        done = subprocess.run(["/usr/bin/python3", script, "--build", build, "--out", bad,
                               "--suites", "nope"], capture_output=True, text=True)
        check("an unknown suite is refused and writes nothing",
              done.returncode != 0 and "unknown suite 'nope'" in done.stderr
              and not os.path.exists(bad), done.stderr)
    if failures:
        print(f"{failures} check(s) failed")
        return 1
    print("all results.py checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
