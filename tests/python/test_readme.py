"""The README's Python example runs as printed."""

import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR


def test_readme_python_example_runs(tmp_path):
    text = open(os.path.join(SOURCE_DIR, "README.md"), encoding="utf-8").read()
    match = re.search(r"<!-- python example[^>]*-->\n```python\n(.*?)```", text, re.S)
    assert match, "README.md has no marked python example"
    code = match.group(1)
    assert len(code.strip().splitlines()) <= 10
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr
    outcome, observations, policy = done.stdout.split()
    assert policy == "widest_gap" and 1 <= int(observations) <= 3
