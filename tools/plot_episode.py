#!/usr/bin/python3
"""Plots of vantage episodes (episode.json, schemas vantage.episode/1 to /3).

  tools/plot_episode.py runs/X/episode.json                 # X/utility.png, X/probabilities.png
  tools/plot_episode.py --compare greedy.json bfs.json --out cost.png

The first form draws, per step, the utility f = 1 - M and every hypothesis' normalised
probability (the paper's Fig 6). --compare draws f against cumulative cost (eq. 11) for several
episodes on one scene, e.g. greedy against BFS (the paper's Figs 7 and 8).
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    try:
        with open(path) as f:
            episode = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_episode: cannot read {path}: {e}")
    # Version 2 adds result and scene-generation fields; the fields plotted are in both.
    if episode.get("schema") not in ("vantage.episode/1", "vantage.episode/2", "vantage.episode/3"):
        sys.exit(f"plot_episode: {path}: field 'schema' is not vantage.episode/1, /2 or /3")
    return episode


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    os.replace(tmp, path)
    plt.close(fig)
    print(f"wrote {path}")


def cumulative_cost(episode):
    """Cost spent before each observation: 0 for the first, then the sum of the moves."""
    costs, total = [], 0.0
    for step in episode["steps"]:
        costs.append(total)
        move = step.get("move")
        if move and move.get("ok"):
            total += move["cost"]["total"]
    return costs


def title(episode):
    inputs = episode["inputs"]
    return (f"{inputs['scene']} · {inputs['policy']} · seed {inputs['seed']} · "
            f"{episode['result']['outcome']}")


def plot_single(path, out_dir):
    episode = load(path)
    steps = episode["steps"]
    q = episode["inputs"].get("utility_threshold")
    xs = list(range(len(steps)))

    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.plot(xs, [s["f"] for s in steps], "o-", color="tab:blue", label="f = 1 − M")
    if q is not None:
        ax.axhline(q, color="gray", ls="--", lw=1, label=f"Q = {q}")
    ax.set_xlabel("observation")
    ax.set_ylabel("utility f")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xticks(xs)
    ax.set_title(title(episode), fontsize=9)
    ax.legend(fontsize=8, loc="lower right")
    save(fig, os.path.join(out_dir, "utility.png"))

    fig, ax = plt.subplots(figsize=(6, 3.6))
    count = max((len(s["hypotheses"]) for s in steps), default=0)
    classes = sorted({h["class"] for s in steps for h in s["hypotheses"]})
    colours = {c: plt.cm.tab10(i % 10) for i, c in enumerate(classes)}
    for i in range(count):
        ys = [s["hypotheses"][i]["p_normalised"] if i < len(s["hypotheses"]) else None
              for s in steps]
        cls = next(s["hypotheses"][i]["class"] for s in steps if i < len(s["hypotheses"]))
        ax.plot(xs, ys, "-", marker=".", color=colours[cls], alpha=0.8, lw=1)
    for c in classes:
        ax.plot([], [], color=colours[c], label=c)
    ax.set_xlabel("observation")
    ax.set_ylabel("normalised probability")
    ax.set_xticks(xs)
    ax.set_title(f"{count} hypotheses · " + title(episode), fontsize=9)
    if classes:
        ax.legend(fontsize=8, loc="upper left")
    save(fig, os.path.join(out_dir, "probabilities.png"))


def plot_compare(paths, out):
    fig, ax = plt.subplots(figsize=(5.5, 3.4))
    for path in paths:
        episode = load(path)
        costs = cumulative_cost(episode)
        label = (f"{episode['inputs']['policy']} ({episode['result']['outcome']}, "
                 f"cost {episode['totals']['cost']['total']:.2f})")
        ax.step(costs, [s["f"] for s in episode["steps"]], where="post", marker="o", label=label)
    ax.set_xlabel("cumulative cost c(A)")
    ax.set_ylabel("utility f")
    ax.set_ylim(-0.02, 1.02)
    ax.set_title(load(paths[0])["inputs"]["scene"], fontsize=9)
    ax.legend(fontsize=8, loc="lower right")
    save(fig, out)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("episodes", nargs="+", help="episode.json files")
    parser.add_argument("--compare", action="store_true",
                        help="f against cumulative cost, one line per episode")
    parser.add_argument("--out", help="output PNG (--compare) or directory (default: beside)")
    args = parser.parse_args()
    if args.compare:
        plot_compare(args.episodes, args.out or "cost_comparison.png")
    else:
        for path in args.episodes:
            plot_single(path, args.out or os.path.dirname(os.path.abspath(path)))


if __name__ == "__main__":
    main()
