#!/usr/bin/python3
"""The documentation's own check: README.md, CHANGELOG.md and docs/*.md.

  docs_check.py SOURCE_DIR VANTAGE [--only PAGE]...

- Every fenced block opened with ```sh runnable is run with bash (-e -u -o pipefail) and must exit
  0. The blocks of one page run in order in one scratch directory, so a later block may use what
  an earlier one wrote; `vantage` is the built program (first on PATH), and assets/, robots/ and
  tools/ are the source tree's (symlinks). tools/run.sh is not allowed in a runnable block (it
  builds); a block must keep its sizes small (each is cut at 180 s).
- Every relative link [text](path#anchor) resolves: the file exists and, for a Markdown page, the
  anchor is one of its headings (GitHub's slugs).
- README.md has at most 250 lines; no page but docs/results.md and CHANGELOG.md holds a commit
  hash, a date or the words "session" / "earlier build" (the docs say what is, today).
"""
import argparse
import glob
import os
import re
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^(```+|~~~+)\s*(\S*)\s*(.*)$")
LINK = re.compile(r"(?<!!)\[([^\]]*)\]\(([^)\s]+)\)|!\[([^\]]*)\]\(([^)\s]+)\)")
HISTORY = re.compile(r"[0-9a-f]{7,}|session|earlier build|2026-")
HISTORY_EXEMPT = {"CHANGELOG.md", "docs/results.md"}
MAX_README_LINES = 250
BLOCK_TIMEOUT_S = 180


def pages(root):
    found = [p for p in ["README.md", "CHANGELOG.md"] if os.path.isfile(os.path.join(root, p))]
    found += sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs", "*.md")))
    return found


def parse(text):
    """(blocks, prose_lines): fenced blocks as (line, info, rest, body) and the lines outside them,
    each as (line number, text)."""
    blocks, prose = [], []
    fence = None
    for n, line in enumerate(text.split("\n"), 1):
        m = FENCE.match(line)
        if fence is None and m:
            fence = (m.group(1), n, m.group(2), m.group(3), [])
        elif fence is not None and line.startswith(fence[0]) and line.strip() == fence[0]:
            blocks.append((fence[1], fence[2], fence[3], "\n".join(fence[4])))
            fence = None
        elif fence is not None:
            fence[4].append(line)
        else:
            prose.append((n, line))
    return blocks, prose


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation but - and _ dropped, spaces to -."""
    s = heading.strip().lower()
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def anchors(path):
    with open(path) as f:
        _, prose = parse(f.read())
    seen, result = {}, set()
    for _, line in prose:
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if m:
            base = slug(m.group(1))
            k = seen.get(base, 0)
            result.add(base if k == 0 else f"{base}-{k}")
            seen[base] = k + 1
    return result


def check_links(root, page, prose):
    errors = []
    for n, line in prose:
        line = re.sub(r"`[^`]*`", "", line)  # code spans are not links
        for m in LINK.finditer(line):
            target = m.group(2) or m.group(4)
            if re.match(r"^[a-z]+:", target):
                continue  # http:, https:, mailto:
            path, _, anchor = target.partition("#")
            full = os.path.normpath(os.path.join(root, os.path.dirname(page), path)) if path \
                else os.path.join(root, page)
            if not os.path.exists(full):
                errors.append(f"{page}:{n}: link to {target}: {os.path.relpath(full, root)} "
                              "does not exist")
            elif anchor and full.endswith(".md") and anchor not in anchors(full):
                errors.append(f"{page}:{n}: link to {target}: no heading #{anchor} in "
                              f"{os.path.relpath(full, root)}")
    return errors


def check_history(page, text):
    if page in HISTORY_EXEMPT:
        return []
    return [f"{page}:{n}: history belongs in CHANGELOG.md: {line.strip()}"
            for n, line in enumerate(text.split("\n"), 1) if HISTORY.search(line)]


def run_blocks(root, vantage, page, blocks):
    runnable = [(n, body) for n, info, rest, body in blocks
                if info == "sh" and "runnable" in rest.split()]
    if not runnable:
        return [], 0
    errors = []
    with tempfile.TemporaryDirectory(prefix="docs-check-") as tmp:
        bin_dir = os.path.join(tmp, ".bin")
        os.makedirs(bin_dir)
        os.symlink(os.path.abspath(vantage), os.path.join(bin_dir, "vantage"))
        work = os.path.join(tmp, "work")
        os.makedirs(work)
        for name in ("assets", "robots", "tools"):
            os.symlink(os.path.join(root, name), os.path.join(work, name))
        env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""))
        env.pop("VANTAGE_CAMPAIGN_WORKER", None)
        for n, body in runnable:
            if re.search(r"(^|[\s;&|(])tools/run\.sh\b", body):
                errors.append(f"{page}:{n}: a runnable block may not call tools/run.sh (it builds)")
                continue
            t0 = time.monotonic()
            try:
                done = subprocess.run(["bash", "-euo", "pipefail", "-c", body], cwd=work, env=env,
                                      capture_output=True, text=True, timeout=BLOCK_TIMEOUT_S)
                status, out = done.returncode, done.stdout + done.stderr
            except subprocess.TimeoutExpired as e:
                status, out = "timeout", (e.stdout or b"").decode() + (e.stderr or b"").decode()
            took = time.monotonic() - t0
            first = body.strip().split("\n")[0]
            if status != 0:
                tail = "\n".join("     " + l for l in out.strip().split("\n")[-15:])
                errors.append(f"{page}:{n}: block exited {status} after {took:.1f} s: {first}\n"
                              f"{tail}")
            else:
                print(f"ok   {page}:{n} ran in {took:.1f} s: {first}")
    return errors, len(runnable)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("source_dir")
    parser.add_argument("vantage")
    parser.add_argument("--only", action="append", help="check only these pages")
    parser.add_argument("--no-run", action="store_true", help="links and rules only")
    args = parser.parse_args()
    root = os.path.abspath(args.source_dir)
    errors, ran = [], 0
    checked = [p for p in pages(root) if not args.only or p in args.only]
    if not checked:
        sys.exit("docs_check: no page to check")
    for page in checked:
        with open(os.path.join(root, page)) as f:
            text = f.read()
        blocks, prose = parse(text)
        errors += check_links(root, page, prose)
        errors += check_history(page, text)
        if page == "README.md" and text.count("\n") > MAX_README_LINES:
            errors.append(f"README.md: {text.count(chr(10))} lines, more than {MAX_README_LINES}")
        if not args.no_run:
            e, n = run_blocks(root, args.vantage, page, blocks)
            errors += e
            ran += n
    for e in errors:
        print("FAIL " + e)
    print(f"{len(checked)} pages, {ran} runnable blocks: {len(errors)} problem(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
