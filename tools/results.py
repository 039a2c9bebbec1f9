#!/usr/bin/python3
"""Writes docs/results.md: the benchmarks and the benchmark suites, measured on this machine.

  tools/run.sh results            # short sizes (under 20 minutes on 2 cores)
  tools/run.sh results --full     # the published sizes: seeds 0..199 per suite, 3 repetitions

Runs every benchmark in BUILD/bench (Google Benchmark), the campaign suites (visible, occluded,
heavy) for greedy and BFS, and the four paper scenes with each policy, then writes the tables with
one header: CPU model, cores, load average before and after, date, commit. Every figure the docs
quote comes from this page; the page is written only by this script (atomically, at the end).
Scratch output goes to BUILD/results/ (campaign directories, episode records, benchmark JSON).
"""
import argparse
import datetime
import json
import math
import os
import platform
import re
import resource
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The suites: what `vantage campaign --suite NAME` runs, or, on a build without --suite, the
# campaign options that define them.
SUITE_OPTIONS = {
    "visible": ["--visible", "0.9..1", "--graspable"],
    "occluded": ["--visible", "0.2..0.7", "--graspable"],
    "heavy": ["--visible", "0.05..0.3"],
}
SUITE_TEXT = {
    "visible": "target ≥ 90 % visible from the start view, graspable by an oracle",
    "occluded": "target 20–70 % visible, graspable by an oracle",
    "heavy": "target 5–30 % visible",
}
POLICIES = ["greedy", "bfs"]
PAPER_SCENES = [f"paper_scene_{k}" for k in range(1, 5)]
SIZES = {  # seeds per suite, benchmark flags
    "short": {"seeds": "0..9", "bench": ["--benchmark_min_time=0.05"]},
    "full": {"seeds": "0..199", "bench": ["--benchmark_repetitions=3",
                                         "--benchmark_report_aggregates_only=true"]},
}


def log(text):
    print(f"[results {time.strftime('%H:%M:%S')}] {text}", file=sys.stderr, flush=True)


def run(cmd, **kw):
    log(" ".join(cmd))
    done = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if done.returncode != 0:
        sys.exit(f"results: {' '.join(cmd)} exited {done.returncode}\n"
                 f"{done.stdout[-3000:]}{done.stderr[-3000:]}")
    return done.stdout


def machine():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    usable = len(os.sched_getaffinity(0))
    return model, os.cpu_count(), usable


def commit():
    def git(*args):
        return subprocess.run(["git", "-C", ROOT] + list(args), capture_output=True,
                              text=True).stdout.strip()
    head = git("rev-parse", "--short=10", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--untracked-files=no", "--", ".", ":!docs/results.md")
    return head + (" with uncommitted changes" if dirty else "")


# --- benchmarks ----------------------------------------------------------------------------

def run_benchmarks(build, work, flags, only):
    rows = []
    bench_dir = os.path.join(build, "bench")
    for name in sorted(os.listdir(bench_dir)) if os.path.isdir(bench_dir) else []:
        if only and name.removeprefix("bench_") not in only:
            continue
        exe = os.path.join(bench_dir, name)
        if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
            continue
        out = os.path.join(work, f"{name}.json")
        t0 = time.monotonic()
        run([exe, f"--benchmark_out={out}", "--benchmark_out_format=json"] + flags, cwd=work)
        with open(out) as f:
            data = json.load(f)
        for b in data["benchmarks"]:
            if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
                continue
            rows.append((name.removeprefix("bench_"), b))
        log(f"{name}: {time.monotonic() - t0:.0f} s")
    return rows


def number(x):
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return str(x)
    if x == 0 or not math.isfinite(x):
        return str(x)
    if abs(x) >= 1e6 or abs(x) < 1e-3:
        return f"{x:.3g}"
    if abs(x) >= 100:
        return f"{x:.0f}"
    return f"{x:.3g}"


STANDARD_KEYS = {"name", "family_index", "per_family_instance_index", "run_name", "run_type",
                 "repetitions", "repetition_index", "threads", "iterations", "real_time",
                 "cpu_time", "time_unit", "aggregate_name", "aggregate_unit", "error_occurred",
                 "error_message", "label"}


def benchmark_table(rows):
    lines = ["| benchmark | case | wall | CPU (calling thread) | iterations | counters |",
             "|---|---|---|---|---|---|"]
    for binary, b in rows:
        unit = b.get("time_unit", "ns")
        name = b.get("run_name", b["name"])
        counters = ", ".join(f"{k} {number(v)}" for k, v in b.items()
                             if k not in STANDARD_KEYS and isinstance(v, (int, float)))
        wall = "error: " + b["error_message"] if b.get("error_occurred") else \
            f"{number(b['real_time'])} {unit}"
        cpu = "" if b.get("error_occurred") else f"{number(b['cpu_time'])} {unit}"
        iterations = b.get("iterations", "")
        iterations = f"{iterations:,}" if isinstance(iterations, int) else iterations
        lines.append(f"| {binary} | `{name}` | {wall} | {cpu} | {iterations} | "
                     f"{counters} |")
    return "\n".join(lines)


# --- suites ----------------------------------------------------------------------------------

def supports_suites(vantage):
    help_text = subprocess.run([vantage, "campaign", "--help"], capture_output=True,
                               text=True).stdout
    return "--suite" in help_text


def run_suite(vantage, work, suite, seeds, jobs, use_suite_option, episode_args):
    out = os.path.join(work, "suites", suite)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    define = ["--suite", suite] if use_suite_option else SUITE_OPTIONS[suite]
    cmd = [vantage, "campaign", "--seeds", seeds, "--policies", ",".join(POLICIES),
           "--jobs", str(jobs), "--progress-every", "60", "--out", out] + define + \
        [f"--episode-arg={a}" for a in episode_args]
    t0 = time.monotonic()
    run(cmd, cwd=work)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    log(f"suite {suite}: {time.monotonic() - t0:.0f} s")
    shown = ["vantage", "campaign", "--suite", suite] if use_suite_option else \
        ["vantage", "campaign"] + SUITE_OPTIONS[suite]
    shown += ["--seeds", seeds, "--policies", ",".join(POLICIES), "--jobs", str(jobs)] + \
        [f"--episode-arg={a}" for a in episode_args]
    return summary, " ".join(shown)


def interval(pair):
    return f"[{pair[0]:.2f}, {pair[1]:.2f}]" if pair and None not in pair else "–"


def fixed(x, digits=2):
    return "–" if x is None else f"{x:.{digits}f}"


PRIORS = ("collision", "visibility", "free_space", "shape")


def percent(x):
    return "–" if x is None else f"{100.0 * x:.1f} %"


def truth_probe_table(summary):
    """The truth probe per policy (docs/episodes.md#the-truth-probe): the share of views in
    which each prior vetoed the true hypothesis, its median fitness weight, and how often the
    belief held it; nothing for summaries without the probe."""
    probes = {p: s["truth_probe"] for p, s in summary["policies"].items() if s.get("truth_probe")}
    if not probes:
        return []
    lines = ["", "Truth probe (the true hypothesis weighed at every view with the planner's own "
             "weight function): share of views each prior vetoed it, its median fitness weight, "
             "and whether the belief held it.", "",
             "| policy | views | " + " | ".join(p.replace("_", " ") + " veto" for p in PRIORS) +
             " | median fitness weight | truth generated | in belief at end | MAP at end |",
             "|---|---|" + "---|" * len(PRIORS) + "---|---|---|---|"]
    for policy, t in probes.items():
        priors = t.get("priors", {})
        vetoes = " | ".join(percent(priors.get(p, {}).get("view_rate")) for p in PRIORS)
        weight = t.get("fitness_weight", {}).get("median")
        lines.append(f"| {policy} | {t.get('views', 0)} | {vetoes} | {fixed(weight, 3)} | "
                     f"{percent(t.get('generated_rate'))} | "
                     f"{percent(t.get('in_belief_at_end_rate'))} | "
                     f"{percent(t.get('most_probable_at_end_rate'))} |")
    return lines + [""]


def suite_section(suite, summary, command):
    lines = [f"### {suite}: {SUITE_TEXT[suite]}", "", f"`{command}`", ""]
    has_recognized = any("recognized" in s or "recognized_rate" in s
                         for s in summary["policies"].values())
    head = "| policy | episodes | success | 95 % Wilson |"
    rule = "|---|---|---|---|"
    if has_recognized:
        head += " recognized | 95 % Wilson |"
        rule += "---|---|"
    head += " errors | mean cost | mean observations | commonest failures |"
    rule += "---|---|---|---|"
    lines += [head, rule]
    for policy, s in summary["policies"].items():
        outcomes = s.get("outcomes", {})
        errors = sum(v for k, v in outcomes.items() if k in ("error", "timeout"))
        failures = sorted(s.get("failure_reasons", {}).items(), key=lambda kv: -kv[1]["count"])
        common = ", ".join(f"{k} {v['count']}" for k, v in failures[:3]) or "–"
        row = (f"| {policy} | {s['episodes']} | {s['successes']} ({s['success_rate']:.2f}) | "
               f"{interval(s['success_rate_wilson95'])} |")
        if has_recognized:
            rec = s.get("recognized", 0)
            rate = s.get("recognized_rate", rec / s["episodes"] if s["episodes"] else 0.0)
            row += f" {rec} ({rate:.2f}) | {interval(s.get('recognized_rate_wilson95'))} |"
        row += (f" {errors} | {fixed(s.get('cost_mean'))} | {fixed(s.get('observations_mean'))} |"
                f" {common} |")
        lines.append(row)
    paired = summary.get("greedy_vs_bfs")
    if paired and paired.get("success"):
        sp = paired["success"]
        lines += ["", f"Paired on {sp['paired_seeds']} seeds: both won {sp['both']}, greedy "
                  f"only {sp['greedy_only']}, BFS only {sp['bfs_only']}, neither {sp['neither']}; "
                  f"exact McNemar p = {sp['mcnemar_exact_p']:.2g}."]
        won = paired.get("both_succeeded", {})
        if won.get("seeds"):
            lines.append(f"Greedy/BFS cost ratio on the {won['seeds']} seeds both won: "
                         f"{fixed(won['cost_ratio'])} (bootstrap "
                         f"{interval(won['cost_ratio_bootstrap95'])}); on the "
                         f"{paired['paired_seeds']} seeds both finished: "
                         f"{fixed(paired['cost_ratio'])} "
                         f"({interval(paired['cost_ratio_bootstrap95'])}).")
    lines += truth_probe_table(summary)
    t = summary.get("throughput")
    if t:
        cpu = f", {t['mean_episode_cpu_s']:.2f} s CPU per episode" \
            if "mean_episode_cpu_s" in t else ""
        lines.append(f"Throughput: {t['episodes_per_hour']:.0f} episodes/hour with {t['jobs']} "
                     f"jobs ({t['episodes']} episodes{cpu}).")
    return "\n".join(lines)


# --- paper scenes ----------------------------------------------------------------------------

def run_paper(vantage, work, scenes, episode_args):
    rows = {}
    for scene in scenes:
        for policy in POLICIES:
            out = os.path.join(work, "paper", f"{scene}-{policy}")
            shutil.rmtree(out, ignore_errors=True)
            run([vantage, "episode", "--scene", os.path.join(ROOT, "assets", "scenes",
                                                             scene + ".yaml"),
                 "--policy", policy, "--out", out] + episode_args, cwd=work)
            with open(os.path.join(out, "episode.json")) as f:
                rows[(scene, policy)] = json.load(f)
    return rows


def paper_section(rows, scenes):
    lines = ["| scene | " + " | ".join(POLICIES) + " |", "|---|" + "---|" * len(POLICIES)]
    for scene in scenes:
        cells = []
        for policy in POLICIES:
            e = rows[(scene, policy)]
            r, t = e["result"], e["totals"]
            cells.append(f"{r['outcome']}, {t['observations']} observations, cost "
                         f"{t['cost']['total']:.1f}, {e['timings']['total_s']:.1f} s wall")
        lines.append(f"| {scene} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


# --- the page --------------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="build directory")
    parser.add_argument("--full", action="store_true", help="the published sizes")
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "results.md"))
    parser.add_argument("--work", help="scratch directory (default BUILD/results)")
    parser.add_argument("--jobs", type=int, default=len(os.sched_getaffinity(0)),
                        help="campaign workers (default: the usable cores)")
    parser.add_argument("--skip", action="append", default=[],
                        choices=["bench", "suites", "paper"], help="leave a part out")
    parser.add_argument("--suites", help="comma-separated suites (default: all)")
    parser.add_argument("--seeds", help="seed range of every suite (default: by size)")
    parser.add_argument("--scenes", help="comma-separated paper scene numbers (default: 1,2,3,4)")
    parser.add_argument("--bench", action="append", default=[],
                        help="only this benchmark binary (repeatable, e.g. pose_bench)")
    parser.add_argument("--episode-arg", action="append", default=[],
                        help="an argument for every episode (repeatable; the page says so)")
    args = parser.parse_args()
    suites = args.suites.split(",") if args.suites else list(SUITE_OPTIONS)
    for s in suites:
        if s not in SUITE_OPTIONS:
            sys.exit(f"results: --suites: unknown suite '{s}' (known: {', '.join(SUITE_OPTIONS)})")
    scenes = [f"paper_scene_{k}" for k in args.scenes.split(",")] if args.scenes \
        else PAPER_SCENES
    size = "full" if args.full else "short"
    vantage = os.path.join(args.build, "tools", "vantage")
    if not os.access(vantage, os.X_OK):
        sys.exit(f"results: {vantage} is not built (tools/run.sh build)")
    work = os.path.abspath(args.work or os.path.join(args.build, "results"))
    os.makedirs(work, exist_ok=True)
    model, cores, usable = machine()
    measured_commit = commit()
    load_before = os.getloadavg()
    started = datetime.datetime.now(datetime.timezone.utc)
    t0 = time.monotonic()

    sections = []
    if "suites" not in args.skip:
        use_suite = supports_suites(vantage)
        seeds = args.seeds or SIZES[size]["seeds"]
        parts = [suite_section(s, *run_suite(vantage, work, s, seeds, args.jobs, use_suite,
                                             args.episode_arg))
                 for s in suites]
        sections.append("## Suites\n\nRandom clutter scenes (4–10 objects), each seed one scene "
                        "that both policies see. Success: the right class, the pose within 2 cm "
                        "and 15° modulo symmetry, and a grasp that closes on the target in "
                        "Bullet. Intervals are 95 % Wilson (rates) and seeded bootstrap (cost "
                        "ratios).\n\n" + "\n\n".join(parts))
    if "paper" not in args.skip:
        sections.append("## Paper scenes\n\n`vantage episode --scene "
                        "assets/scenes/paper_scene_K.yaml --policy P` (default parameters, "
                        "2 threads" + (", " + " ".join(args.episode_arg) if args.episode_arg
                                       else "") + ").\n\n"
                        + paper_section(run_paper(vantage, work, scenes, args.episode_arg), scenes))
    if "bench" not in args.skip:
        rows = run_benchmarks(args.build, work, SIZES[size]["bench"], args.bench)
        note = ("medians of 3 repetitions" if args.full else
                "one run each, minimum time 0.05 s per case (the episode bench: 3 iterations)")
        sections.append("## Benchmarks\n\n`tools/run.sh bench` (Google Benchmark, tests/bench), "
                        f"{note}. Wall is the real time per iteration; CPU is the calling "
                        "thread's unless a counter says otherwise (`cpu_s`, `/cpu-s`: the "
                        "process's).\n\n" + benchmark_table(rows))

    load_after = os.getloadavg()
    took = time.monotonic() - t0
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = children.ru_utime + children.ru_stime
    header = (
        "# Results\n\n"
        "Written by `tools/run.sh results" + (" --full" if args.full else "") + "` "
        "(tools/results.py); do not edit by hand.\n\n"
        "| | |\n|---|---|\n"
        f"| date | {started.strftime('%Y-%m-%d %H:%M UTC')} |\n"
        f"| commit | {measured_commit} |\n"
        f"| machine | {model}, {cores} cores ({usable} usable), {platform.system()} "
        f"{platform.release()} |\n"
        f"| load average (1, 5, 15 min) | before {load_before[0]:.2f} {load_before[1]:.2f} "
        f"{load_before[2]:.2f}; after {load_after[0]:.2f} {load_after[1]:.2f} "
        f"{load_after[2]:.2f} |\n"
        f"| sizes | {size}: suites seeds {args.seeds or SIZES[size]['seeds']}, {args.jobs} jobs"
        + (f"; episodes with {' '.join(args.episode_arg)}" if args.episode_arg else "") + " |\n"
        f"| took | {took / 60:.1f} min wall; {cpu / 60:.1f} min of CPU time in its children "
        f"(on {usable} free cores at least {cpu / 60 / usable:.1f} min) |\n")
    page = header + "\n" + "\n\n".join(sections) + "\n"
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(page)
    os.replace(tmp, args.out)
    log(f"wrote {args.out} in {took / 60:.1f} min")


if __name__ == "__main__":
    main()
