#!/usr/bin/python3
"""HTML report of a vantage campaign directory (results.jsonl, summary.json).

  tools/report.py campaigns/seeds-0-99          # writes DIR/report.html and DIR/report/*.png

Plots: success rate per policy with its 95 % Wilson interval, the cost distribution per policy,
cost against the target's visible fraction, and the histogram of observations; then the summary
tables (failures by kind, success by target class), the step snapshots of the failures that
`vantage report` re-ran into DIR/failures (DIR/failures/index.json), and up to six failures with
their last snapshot where the campaign's episodes wrote snapshots.
"""
import argparse
import glob
import html
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_results(path):
    results = []
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        sys.exit(f"report: cannot read {path}: {e}")
    for line in text.split("\n")[:-1]:  # a fragment after the last newline is ignored
        try:
            results.append(json.loads(line))
        except ValueError:
            pass
    return results


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=100, bbox_inches="tight")
    os.replace(tmp, path)
    plt.close(fig)


def finished(r):
    return r["result"] not in ("error", "timeout")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", help="campaign directory")
    args = parser.parse_args()
    d = args.dir
    results = read_results(os.path.join(d, "results.jsonl"))
    if not results:
        sys.exit(f"report: {d}/results.jsonl holds no results")
    try:
        with open(os.path.join(d, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"report: cannot read {d}/summary.json: {e}")
    policies = sorted(summary["policies"])
    colours = {p: plt.cm.tab10(i % 10) for i, p in enumerate(policies)}
    out = os.path.join(d, "report")
    os.makedirs(out, exist_ok=True)

    fig, ax = plt.subplots(figsize=(4.5, 3))
    for i, p in enumerate(policies):
        s = summary["policies"][p]
        lo, hi = s["success_rate_wilson95"]
        rate = s["success_rate"]
        ax.bar(i, rate, color=colours[p])
        ax.errorbar(i, rate, yerr=[[rate - lo], [hi - rate]], color="black", capsize=4)
    ax.set_xticks(range(len(policies)), policies)
    ax.set_ylim(0, 1)
    ax.set_ylabel("success rate (95 % Wilson)")
    save(fig, os.path.join(out, "success.png"))

    fig, ax = plt.subplots(figsize=(4.5, 3))
    data = [[r["cost"] for r in results if r["policy"] == p and finished(r)] for p in policies]
    ax.boxplot([x if x else [0] for x in data], labels=policies)
    ax.set_ylabel("cost c(A), finished episodes")
    save(fig, os.path.join(out, "cost.png"))

    fig, ax = plt.subplots(figsize=(4.5, 3))
    for p in policies:
        pts = [(r["visible_fraction"], r["cost"]) for r in results
               if r["policy"] == p and finished(r) and r.get("visible_fraction", -1) >= 0]
        if pts:
            ax.scatter(*zip(*pts), s=10, color=colours[p], label=p, alpha=0.7)
    ax.set_xlabel("target visible fraction at the start view")
    ax.set_ylabel("cost c(A)")
    ax.legend(fontsize=8)
    save(fig, os.path.join(out, "cost_vs_visible.png"))

    fig, ax = plt.subplots(figsize=(4.5, 3))
    top = max((r["observations"] for r in results), default=1)
    bins = [b - 0.5 for b in range(1, top + 2)]
    ax.hist([[r["observations"] for r in results if r["policy"] == p and finished(r)]
             for p in policies], bins=bins, label=policies,
            color=[colours[p] for p in policies])
    ax.set_xlabel("observations")
    ax.set_ylabel("episodes")
    ax.legend(fontsize=8)
    save(fig, os.path.join(out, "observations.png"))

    rows = "".join(
        f"<tr><td>{html.escape(p)}</td><td>{s['episodes']}</td><td>{s['success_rate']:.3f}</td>"
        f"<td>[{s['success_rate_wilson95'][0]:.3f}, {s['success_rate_wilson95'][1]:.3f}]</td>"
        f"<td>{s['cost_mean'] if s['cost_mean'] is None else round(s['cost_mean'], 3)}</td>"
        f"<td>{s['observations_mean'] if s['observations_mean'] is None else round(s['observations_mean'], 2)}</td></tr>"
        for p, s in ((p, summary["policies"][p]) for p in policies))
    paired = summary.get("greedy_vs_bfs")
    paired_html = ""
    if paired:
        lo, hi = paired["cost_ratio_bootstrap95"]
        paired_html = (f"<p>Greedy vs BFS on {paired['paired_seeds']} seeds both finished: cost ratio "
                       f"{paired['cost_ratio']} (95 % bootstrap [{lo}, {hi}]); wins "
                       f"{paired['wins']}, ties {paired['ties']}, losses {paired['losses']}.</p>")
        success = paired.get("success")
        if success:
            paired_html += (f"<p>Success on {success['paired_seeds']} paired seeds: both "
                            f"{success['both']}, greedy only {success['greedy_only']}, BFS only "
                            f"{success['bfs_only']}, neither {success['neither']}; exact McNemar "
                            f"p = {success['mcnemar_exact_p']:.3g}.</p>")
        won = paired.get("both_succeeded")
        if won and won["seeds"]:
            wlo, whi = won["cost_ratio_bootstrap95"]
            paired_html += (f"<p>On the {won['seeds']} seeds both succeeded on: cost ratio "
                            f"{won['cost_ratio']} (95 % bootstrap [{wlo}, {whi}]).</p>")
    kinds = summary.get("failure_kinds", [])
    kind_rows = "".join(
        f"<tr><td>{html.escape(k['outcome'] if k['kind'] == k['outcome'] else k['outcome'] + '/' + k['kind'])}</td>"
        f"<td>{k['count']}</td>"
        + "".join(f"<td>{k['by_policy'].get(p, 0)}</td>" for p in policies)
        + f"<td>seed {k['example']['seed']} {html.escape(k['example']['policy'])}: "
        f"{html.escape(k['example']['reason'])}</td></tr>"
        for k in kinds)
    kinds_html = ("<h2>Failures by kind</h2><table><tr><th>kind</th><th>all</th>"
                  + "".join(f"<th>{html.escape(p)}</th>" for p in policies)
                  + f"<th>first example</th></tr>{kind_rows}</table>") if kinds else ""
    def success_table(title, column, breakdown, note=""):
        """successes/episodes per policy for each key of a summary breakdown."""
        rows = "".join(
            f"<tr><td>{html.escape(key)}</td>"
            + "".join(f"<td>{round(cells[p]['success_rate'] * cells[p]['episodes'])}/"
                      f"{cells[p]['episodes']}</td>" if p in cells else "<td>–</td>"
                      for p in policies) + "</tr>"
            for key, cells in sorted(breakdown.items()))
        return (f"<h2>{title}</h2>{note}<table><tr><th>{column}</th>"
                + "".join(f"<th>{html.escape(p)}</th>" for p in policies)
                + f"</tr>{rows}</table>") if breakdown else ""

    class_html = success_table("Success by target class", "target class",
                               summary.get("by_target_class", {}))
    oracle_html = success_table(
        "Success by whether the target could be grasped at all", "target",
        {k: v for k, v in summary.get("by_oracle_graspable", {}).items() if k != "unknown"},
        "<p>An oracle that knew the target's pose: a grasp passing the planner's filter and the "
        "Bullet check (episode.json <code>truth.oracle_graspable</code>).</p>")
    snapshots_html = ""
    try:
        with open(os.path.join(d, "failures", "index.json")) as f:
            index = json.load(f)
    except (OSError, ValueError):
        index = {"episodes": []}
    for e in index.get("episodes", []):
        imgs = "".join(
            f'<a href="{html.escape(i)}"><img src="{html.escape(i)}" width="300" '
            f'title="step {n}"></a> ' for n, i in enumerate(e["images"]))
        note = (f"<br><i>{html.escape(e['note'])}</i>" if e.get("note") else
                " (re-run with --snapshots: same result)")
        snapshots_html += (f"<h3>seed {e['seed']} · {html.escape(e['policy'])}: "
                           f"{html.escape(e['kind'])}</h3><p>{html.escape(e['reason'])}"
                           f"{' — target ' + html.escape(e['target_class']) if e.get('target_class') else ''}"
                           f"{note}</p><p>{imgs or '(no snapshots)'}</p>")
    if snapshots_html:
        snapshots_html = ("<h2>Failure snapshots (re-run)</h2><p>Each step's overview: laser "
                          "points (target yellow), obstacle primitives, surviving hypotheses.</p>"
                          + snapshots_html)
    failures = [r for r in results if r["result"] != "success"][:6]
    failure_html = ""
    for r in failures:
        # A local campaign keeps its episodes in DIR/episodes, a Slurm one in its shards.
        name = f"seed-{r['seed']}-{r['policy']}"
        ep = next((c for c in [os.path.join(d, "episodes", name)] +
                   sorted(glob.glob(os.path.join(d, "shards", "*", "episodes", name)))
                   if os.path.isdir(c)), os.path.join(d, "episodes", name))
        shots = sorted(f for f in os.listdir(ep) if f.startswith("step_") and f.endswith(".png")) \
            if os.path.isdir(ep) else []
        img = (f'<br><img src="{html.escape(os.path.relpath(os.path.join(ep, shots[-1]), d))}" '
               f'width="320">') if shots else ""
        failure_html += (f"<li>seed {r['seed']} · {html.escape(r['policy'])}: "
                         f"<b>{html.escape(r['result'])}</b> — {html.escape(r['reason'])}{img}</li>")
    page = f"""<!doctype html><html><head><meta charset="utf-8"><title>vantage campaign</title>
<style>body{{font-family:sans-serif;max-width:980px;margin:2em auto}}td,th{{padding:2px 8px}}
img{{border:1px solid #ccc}}</style></head><body>
<h1>Campaign {html.escape(os.path.basename(os.path.abspath(d)))}</h1>
<p>{summary['episodes']} episodes over {summary['seeds']} seeds.</p>
<table><tr><th>policy</th><th>episodes</th><th>success</th><th>95 % Wilson</th>
<th>mean cost</th><th>mean observations</th></tr>{rows}</table>{paired_html}
<p><img src="report/success.png"> <img src="report/cost.png"></p>
<p><img src="report/cost_vs_visible.png"> <img src="report/observations.png"></p>
{kinds_html}{class_html}{oracle_html}{snapshots_html}
<h2>Failures (first six)</h2><ul>{failure_html or '<li>none</li>'}</ul>
</body></html>
"""
    tmp = os.path.join(d, ".report.html.tmp")
    with open(tmp, "w") as f:
        f.write(page)
    os.replace(tmp, os.path.join(d, "report.html"))
    print(f"wrote {os.path.join(d, 'report.html')}")


if __name__ == "__main__":
    main()
