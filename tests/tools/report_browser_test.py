#!/usr/bin/python3
"""A campaign's report.html opened in a real browser (headless Chromium).

  report_browser_test.py VANTAGE SCREENSHOT_PNG

Runs a two-episode campaign with one observation each (so at least one episode fails), writes its
report with the failure re-run with snapshots, opens DIR/report.html in headless Chromium (driven
through the DevTools protocol over a pipe: no network port), and checks that
  - the page loads and logs no console error, no uncaught exception and no failed resource load;
  - every image of the page decodes (HTMLImageElement.decode()) and has a size;
  - the screenshot is not blank (enough pixels differ from the background, several colours).
The screenshot is written to SCREENSHOT_PNG (docs/images/report.png is one). Exits 77 (skipped)
with a message when Chromium is not installed.
"""
import base64
import collections
import fcntl
import io
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--hide-scrollbars", "--remote-debugging-pipe",
]
VIEWPORT = (1100, 900)
MAX_HEIGHT = 4000


def _as_fds_3_and_4(read_fd, write_fd):
    """In the child before exec: the browser reads commands on fd 3 and writes answers to fd 4."""
    high_read = fcntl.fcntl(read_fd, fcntl.F_DUPFD, 10)  # out of the way of 3 and 4 first
    high_write = fcntl.fcntl(write_fd, fcntl.F_DUPFD, 10)
    os.dup2(high_read, 3)
    os.dup2(high_write, 4)


class DevTools:
    """The Chrome DevTools protocol over --remote-debugging-pipe (fd 3 in, fd 4 out, NUL-framed)."""

    def __init__(self, chromium, profile_dir, log):
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()
        self._proc = subprocess.Popen(
            [chromium] + CHROMIUM_FLAGS + [f"--user-data-dir={profile_dir}", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=log, stderr=log,
            pass_fds=(3, 4), preexec_fn=lambda: _as_fds_3_and_4(to_browser_r, from_browser_w))
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("no answer from Chromium")
            chunk = os.read(self._from_browser, 1 << 16)
            if not chunk:
                raise RuntimeError("Chromium closed the DevTools pipe (crashed?)")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout_s=30.0):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout_s
        while True:
            answer = self._read_message(deadline)
            if answer.get("id") == self._next_id:
                if "error" in answer:
                    raise RuntimeError(f"{method}: {answer['error']}")
                return answer.get("result", {})
            self.events.append(answer)

    def wait_for(self, method, timeout_s=30.0):
        deadline = time.monotonic() + timeout_s
        while True:
            for i, event in enumerate(self.events):
                if event.get("method") == method:
                    return self.events.pop(i)
            self.events.append(self._read_message(deadline))

    def close(self):
        try:
            self.call("Browser.close", timeout_s=5.0)
        except Exception:  # noqa: BLE001 - the process is killed below anyway
            pass
        try:
            self._proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self._proc.kill()
            self._proc.wait()


def console_errors(events):
    """Console errors, uncaught exceptions and failed loads among the DevTools events."""
    errors = []
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            errors.append("console." + params["type"] + ": " + " ".join(
                str(a.get("value", a.get("description", ""))) for a in params.get("args", [])))
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            errors.append("exception: " + details.get("exception", {}).get(
                "description", details.get("text", "")))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            entry = params["entry"]
            errors.append(f"log: {entry.get('text')} {entry.get('url', '')}".strip())
    return errors


def blank_reason(png_bytes):
    """Why the screenshot counts as blank, or None: a page of text and plots has many pixels that
    differ from its background colour and more than a handful of colours."""
    from PIL import Image
    image = Image.open(io.BytesIO(png_bytes)).convert("RGB")
    pixels = list(image.getdata())
    background = collections.Counter(pixels).most_common(1)[0][0]
    differing = sum(1 for p in pixels if max(abs(a - b) for a, b in zip(p, background)) > 40)
    colours = len(set(pixels[:: max(1, len(pixels) // 20000)]))
    if differing < 0.02 * len(pixels):
        return f"only {differing} of {len(pixels)} pixels differ from the background {background}"
    if colours < 16:
        return f"only {colours} colours"
    return None


def run(cmd, **kw):
    done = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if done.returncode != 0:
        sys.exit(f"FAIL {' '.join(cmd)}: exit {done.returncode}\n{done.stdout}{done.stderr}")
    return done.stdout


def main():
    vantage, screenshot_path = sys.argv[1], sys.argv[2]
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIP: Chromium is not installed (Debian's chromium; tools/setup.sh installs it)")
        return 77
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ)
        env.pop("VANTAGE_CAMPAIGN_WORKER", None)
        campaign = os.path.join(tmp, "c")
        run([vantage, "campaign", "--seeds", "0..1", "--policies", "greedy", "--objects", "5..5",
             "--episode-arg=--max-observations=1", "--jobs", "1", "--out", campaign], env=env)
        run([vantage, "report", campaign, "--failure-snapshots", "1"], env=env)
        page = os.path.join(campaign, "report.html")
        with open(page) as f:
            source = f.read()
        expected_images = source.count("<img ")
        print(f"report.html: {len(source)} bytes, {expected_images} <img> elements")

        with open(os.path.join(tmp, "chromium.log"), "w") as log:
            browser = DevTools(chromium, os.path.join(tmp, "profile"), log)
            try:
                target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
                session = browser.call("Target.attachToTarget",
                                       {"targetId": target, "flatten": True})["sessionId"]
                for domain in ("Page.enable", "Runtime.enable", "Log.enable"):
                    browser.call(domain, session=session)
                browser.call("Emulation.setDeviceMetricsOverride",
                             {"width": VIEWPORT[0], "height": VIEWPORT[1], "deviceScaleFactor": 1,
                              "mobile": False}, session=session)
                browser.call("Page.navigate", {"url": "file://" + os.path.abspath(page)},
                             session=session)
                browser.wait_for("Page.loadEventFired")
                images = json.loads(browser.call("Runtime.evaluate", {
                    "expression": """Promise.all(Array.from(document.images).map(img =>
                        img.decode().then(() => ({src: img.getAttribute('src'), ok: true,
                                                  w: img.naturalWidth, h: img.naturalHeight}),
                                          e => ({src: img.getAttribute('src'), ok: false,
                                                 error: String(e)}))))
                        .then(list => JSON.stringify(list))""",
                    "awaitPromise": True, "returnByValue": True}, session=session)["result"]["value"])
                # The whole page, up to MAX_HEIGHT: the viewport grown to the content's height.
                content = browser.call("Page.getLayoutMetrics", session=session)["cssContentSize"]
                height = min(MAX_HEIGHT, max(VIEWPORT[1], int(math.ceil(content["height"]))))
                browser.call("Emulation.setDeviceMetricsOverride",
                             {"width": VIEWPORT[0], "height": height, "deviceScaleFactor": 1,
                              "mobile": False}, session=session)
                shot = base64.b64decode(browser.call("Page.captureScreenshot", {"format": "png"},
                                                     session=session)["data"])
                browser.call("Runtime.evaluate", {"expression": "1"}, session=session)  # drain
                errors = console_errors(browser.events)
            finally:
                browser.close()

        os.makedirs(os.path.dirname(os.path.abspath(screenshot_path)), exist_ok=True)
        with open(screenshot_path, "wb") as f:
            f.write(shot)

        def check(name, ok, detail=""):
            nonlocal failures
            print(("ok   " if ok else "FAIL ") + name + ("" if ok else f": {detail}"))
            failures += 0 if ok else 1

        check("no console errors, exceptions or failed loads", not errors, "; ".join(errors))
        check(f"the page has its {expected_images} images", len(images) == expected_images > 0,
              f"found {len(images)}")
        bad = [i for i in images if not i["ok"] or i.get("w", 0) == 0 or i.get("h", 0) == 0]
        check("every image decodes", not bad, json.dumps(bad))
        check("a failure snapshot is among them",
              any(i["src"].startswith("failures/") for i in images), json.dumps(images))
        reason = blank_reason(shot)
        check("the screenshot is not blank", reason is None, reason)
        print(f"screenshot: {screenshot_path} ({len(shot)} bytes)")
    if failures:
        print(f"{failures} check(s) failed")
        return 1
    print("all report browser checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
