#!/usr/bin/python3
"""Real records against the published JSON Schemas (docs/*.schema.json).

  schema_test.py VANTAGE SOURCE_DIR

Runs the four paper scenes with the greedy policy and a small campaign (2 seeds x greedy, bfs,
at most 2 observations each), and validates every episode.json against
docs/episode.schema.json and every results.jsonl line against docs/results-line.schema.json.
Then checks that the schemas are strict: a renamed field, a misspelt nested field, a field of
the wrong type, a missing field and another schema version are each rejected.
"""
import copy
import json
import os
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    print("SKIP: python3-jsonschema is not installed (tools/setup.sh installs it)")
    sys.exit(77)

failures = 0


def check(name, ok, detail=""):
    global failures
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else f": {detail}"))
    failures += 0 if ok else 1


def run(cmd):
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"FAIL {' '.join(cmd)}: exit {done.returncode}\n{done.stdout}{done.stderr}")


def validator(path):
    with open(path) as f:
        schema = json.load(f)
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return cls(schema)


def errors_of(v, record):
    return sorted(f"{'/'.join(map(str, e.absolute_path)) or '(top)'}: {e.message}"
                  for e in v.iter_errors(record))


def rejects(v, name, record):
    check("the schema rejects " + name, bool(errors_of(v, record)), "it validates")


def main():
    vantage, source = sys.argv[1], sys.argv[2]
    episode_schema = validator(os.path.join(source, "docs", "episode.schema.json"))
    line_schema = validator(os.path.join(source, "docs", "results-line.schema.json"))
    env = dict(os.environ)
    env.pop("VANTAGE_CAMPAIGN_WORKER", None)
    os.environ.clear()
    os.environ.update(env)
    with tempfile.TemporaryDirectory() as tmp:
        records = {}
        for k in range(1, 5):
            out = os.path.join(tmp, f"paper_scene_{k}")
            run([vantage, "episode", "--scene",
                 os.path.join(source, "assets", "scenes", f"paper_scene_{k}.yaml"),
                 "--policy", "greedy", "--out", out])
            with open(os.path.join(out, "episode.json")) as f:
                records[f"paper_scene_{k} greedy"] = json.load(f)
        campaign = os.path.join(tmp, "c")
        run([vantage, "campaign", "--seeds", "0..1", "--policies", "greedy,bfs", "--objects",
             "4..4", "--episode-arg=--max-observations=2", "--jobs", "2", "--out", campaign])
        lines = []
        with open(os.path.join(campaign, "results.jsonl")) as f:
            lines = [json.loads(line) for line in f]
        for name in sorted(os.listdir(os.path.join(campaign, "episodes"))):
            path = os.path.join(campaign, "episodes", name, "episode.json")
            if os.path.exists(path):
                with open(path) as f:
                    records["campaign " + name] = json.load(f)

    for name, record in records.items():
        e = errors_of(episode_schema, record)
        check(f"episode.json of {name} validates", not e, "; ".join(e[:5]))
    check("the campaign wrote 4 results lines and their episodes",
          len(lines) == 4 and sum(n.startswith("campaign") for n in records) == 4,
          f"{len(lines)} lines")
    for line in lines:
        e = errors_of(line_schema, line)
        check(f"results.jsonl line seed {line.get('seed')} {line.get('policy')} validates", not e,
              "; ".join(e[:5]))

    # Strictness: each mutation of a real record must be rejected.
    base = records["paper_scene_1 greedy"]
    renamed = copy.deepcopy(base)
    renamed["total"] = renamed.pop("totals")
    rejects(episode_schema, "a renamed top-level field (totals -> total)", renamed)
    misspelt = copy.deepcopy(base)
    misspelt["steps"][0]["pose_agrement"] = misspelt["steps"][0].pop("pose_agreement")
    rejects(episode_schema, "a misspelt step field (pose_agreement -> pose_agrement)", misspelt)
    hyp = copy.deepcopy(base)
    first = hyp["steps"][0]["hypotheses"][0]
    first["clas"] = first.pop("class")
    rejects(episode_schema, "a misspelt hypothesis field (class -> clas)", hyp)
    typed = copy.deepcopy(base)
    typed["totals"]["observations"] = str(typed["totals"]["observations"])
    rejects(episode_schema, "a number written as a string (totals.observations)", typed)
    missing = copy.deepcopy(base)
    del missing["result"]["reason_kind"]
    rejects(episode_schema, "a missing field (result.reason_kind)", missing)
    version = copy.deepcopy(base)
    version["schema"] = "vantage.episode/999"
    rejects(episode_schema, "another schema version", version)
    outcome = copy.deepcopy(base)
    outcome["result"]["outcome"] = "succes"
    rejects(episode_schema, "an unknown outcome", outcome)
    line = copy.deepcopy(lines[0]) if lines else {}
    if line:
        line["reasonkind"] = line.pop("reason_kind")
        rejects(line_schema, "a renamed results.jsonl field (reason_kind -> reasonkind)", line)
        line = copy.deepcopy(lines[0])
        line["seed"] = float(line["seed"]) + 0.5
        rejects(line_schema, "a fractional seed", line)

    if failures:
        print(f"{failures} check(s) failed")
        return 1
    print(f"all schema checks passed ({len(records)} episode records, {len(lines)} results lines)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
