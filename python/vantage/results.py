"""Reading a campaign directory (`vantage campaign --out DIR`): its results, summary and episodes."""

import json
import os

__all__ = ["Campaign", "load_campaign"]


def _read_json(path, what):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        raise ValueError(f"{path}: {what} is not valid JSON: {e}") from None


class Campaign:
    """A campaign directory as the runner left it.

    rows: the lines of results.jsonl as dicts, in file order (one per finished (seed, policy));
    frame: the rows as a pandas DataFrame when pandas is importable, else None;
    spec: campaign.json (seeds, policies, options); summary: summary.json, or None before the
    runner wrote one; runs: runs.jsonl's lines (one per invocation or resume).
    """

    def __init__(self, directory, spec, rows, summary, runs):
        self.directory = directory
        self.spec = spec
        self.rows = rows
        self.summary = summary
        self.runs = runs
        try:
            import pandas
        except ImportError:
            self.frame = None
        else:
            self.frame = pandas.DataFrame(rows)

    @property
    def policies(self):
        """The campaign's policies, in the order it was given them."""
        return list(self.spec.get("policies", []))

    def episode_dir(self, seed, policy):
        return os.path.join(self.directory, "episodes", f"seed-{int(seed)}-{policy}")

    def episode(self, seed, policy):
        """The episode.json of (seed, policy) as dicts and lists.

        Raises KeyError when the campaign has no result for it, FileNotFoundError when its episode
        wrote no record (a worker that failed, timed out or crashed: its row says why).
        """
        if not any(r["seed"] == seed and r["policy"] == policy for r in self.rows):
            raise KeyError(f"{self.directory}: no result for seed {seed}, policy {policy}")
        path = os.path.join(self.episode_dir(seed, policy), "episode.json")
        if not os.path.isfile(path):
            row = next(r for r in self.rows if r["seed"] == seed and r["policy"] == policy)
            raise FileNotFoundError(
                f"{path}: no episode record ({row['result']}: {row.get('reason', '')})"
            )
        return _read_json(path, "the episode record")

    def episodes(self):
        """(row, episode record or None) for every row, in file order."""
        for row in self.rows:
            path = os.path.join(self.episode_dir(row["seed"], row["policy"]), "episode.json")
            yield row, (_read_json(path, "the episode record") if os.path.isfile(path) else None)

    def __repr__(self):
        return f"Campaign({self.directory!r}, {len(self.rows)} results, policies {self.policies})"


def load_campaign(directory):
    """Reads the campaign in `directory` (what `vantage campaign --out DIR` wrote).

    Lines of results.jsonl that do not parse (a torn last line of a killed run) are skipped, as
    the runner skips them. Raises FileNotFoundError when the directory holds no campaign.json,
    ValueError naming the file when campaign.json or summary.json is not JSON.
    """
    directory = os.fspath(directory)
    spec_path = os.path.join(directory, "campaign.json")
    if not os.path.isfile(spec_path):
        raise FileNotFoundError(f"{directory} is not a campaign directory (no campaign.json)")
    spec = _read_json(spec_path, "the campaign spec")
    rows = []
    results_path = os.path.join(directory, "results.jsonl")
    if os.path.isfile(results_path):
        with open(results_path, encoding="utf-8") as f:
            for line in f:
                if not line.endswith("\n"):
                    break  # a half-written last line
                try:
                    row = json.loads(line)
                except json.JSONDecodeError:
                    continue
                if isinstance(row, dict) and "seed" in row and "policy" in row:
                    rows.append(row)
    summary_path = os.path.join(directory, "summary.json")
    summary = _read_json(summary_path, "the summary") if os.path.isfile(summary_path) else None
    runs = []
    runs_path = os.path.join(directory, "runs.jsonl")
    if os.path.isfile(runs_path):
        with open(runs_path, encoding="utf-8") as f:
            for line in f:
                try:
                    runs.append(json.loads(line))
                except json.JSONDecodeError:
                    continue
    return Campaign(directory, spec, rows, summary, runs)
