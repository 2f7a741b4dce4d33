#!/usr/bin/python3
"""Opens a report in headless Chromium and checks its 3-D replays, as a reader's browser would show them.

    check_report.py INDEX_HTML SCREENSHOT_PNG [--players N]

Loads INDEX_HTML#t=2.5 (every player paused at 2.5 s) over the DevTools protocol and checks: the
headline table (this run against the paper) lies within the first HEADLINE_PIXELS pixels of the page,
so it is on the first screen; no console error and no uncaught exception; a rendered replay canvas
for every champion (N, when given); then
saves a screenshot of the first player and checks it loosely: not blank, and the robot's torso and leg
colours are present (only the torso in a SURROGATE report, whose replays have no leg bodies). Exit 0
when every check passes, 1 otherwise (the reasons on stderr), 2 for bad usage or no browser. Needs
Debian's chromium and python3-websocket; the network is never used.
"""

import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

import websocket  # python3-websocket

CHROMIUM = os.environ.get("EVOSIG_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
TIMEOUT = 90.0  # seconds for the page to load and draw; generous for a loaded 2-core machine
TORSO_RGB = (0xE0, 0x70, 0x20)
LEG_RGB = (0x20, 0x50, 0xA0)
HEADLINE_PIXELS = 1000  # the headline table must end within this many CSS pixels of the page's top


def fail(reasons):
    for r in reasons:
        print("check_report: " + r, file=sys.stderr)
    return 1


class DevTools:
    def __init__(self, ws_url):
        self.ws = websocket.create_connection(ws_url, timeout=TIMEOUT)
        self.next_id = 0
        self.events = []

    def call(self, method, **params):
        self.next_id += 1
        my_id = self.next_id
        self.ws.send(json.dumps({"id": my_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == my_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message.get("result", {})
            self.events.append(message)

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        return result.get("result", {}).get("value")


def start_browser(profile):
    args = [CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--hide-scrollbars",
            "--window-size=1280,1800", "--remote-debugging-port=0", f"--user-data-dir={profile}", "about:blank"]
    process = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    port_file = os.path.join(profile, "DevToolsActivePort")
    deadline = time.time() + TIMEOUT
    while time.time() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"{CHROMIUM} exited with status {process.returncode}")
        if os.path.exists(port_file):
            lines = open(port_file).read().split()
            if len(lines) >= 1:
                return process, int(lines[0])
        time.sleep(0.05)
    process.kill()
    raise RuntimeError("the browser did not open its DevTools port")


def page_target(port):
    deadline = time.time() + TIMEOUT
    while time.time() < deadline:
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10) as r:
            for target in json.load(r):
                if target.get("type") == "page":
                    return target["webSocketDebuggerUrl"]
        time.sleep(0.05)
    raise RuntimeError("no page target")


def console_errors(events):
    errors = []
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.exceptionThrown":
            d = params.get("exceptionDetails", {})
            errors.append("uncaught: " + (d.get("exception", {}).get("description") or d.get("text", "")))
        elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            errors.append("console.error: " + " ".join(str(a.get("value", a.get("description", "")))
                                                        for a in params.get("args", [])))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            errors.append("log: " + params["entry"].get("text", ""))
    return errors


def near(pixels, rgb, tolerance):
    import numpy as np
    target = np.array(rgb, dtype=float) / 255.0
    return int((np.abs(pixels[:, :, :3] - target).max(axis=2) < tolerance).sum())


def check_screenshot(path, surrogate=False):
    """(reasons, summary): not blank, and the torso's and legs' colours present (lit, so loosely).
    A SURROGATE report's traces have a torso and no leg bodies (common/eval/surrogate.h): no legs asked."""
    import matplotlib.image
    import numpy as np
    pixels = matplotlib.image.imread(path)
    reasons = []
    spread = float(pixels[:, :, :3].std())
    torso = near(pixels, TORSO_RGB, 0.25)
    legs = near(pixels, LEG_RGB, 0.25)
    if spread < 0.02:
        reasons.append(f"the screenshot is blank (pixel spread {spread:.4f})")
    if torso < 50:
        reasons.append(f"no torso in the screenshot ({torso} torso-coloured pixels)")
    if legs < 50 and not surrogate:
        reasons.append(f"no legs in the screenshot ({legs} leg-coloured pixels)")
    return reasons, f"spread {spread:.3f}, torso pixels {torso}, leg pixels {legs}, size {pixels.shape[1]}x{pixels.shape[0]}"


def main(argv):
    if len(argv) < 3 or not os.path.exists(argv[1]):
        print(__doc__, file=sys.stderr)
        return 2
    page, screenshot = os.path.abspath(argv[1]), argv[2]
    players = int(argv[argv.index("--players") + 1]) if "--players" in argv else None
    if not os.path.exists(CHROMIUM):
        print(f"check_report: no browser at {CHROMIUM} (apt-get install chromium)", file=sys.stderr)
        return 2
    profile = tempfile.mkdtemp(prefix="evosig-chromium-")
    process = None
    try:
        process, port = start_browser(profile)
        tools = DevTools(page_target(port))
        for domain in ("Runtime", "Log", "Page"):
            tools.call(domain + ".enable")
        tools.call("Page.navigate", url="file://" + page + "#t=2.5")
        deadline = time.time() + TIMEOUT
        ready = None
        while time.time() < deadline and ready is None:
            ready = tools.evaluate("document.body && document.body.dataset.replaysReady || null")
            if ready is None:
                time.sleep(0.2)
        reasons = []
        if ready is None:
            reasons.append(f"the replays did not start within {TIMEOUT:.0f} s")
        headline = tools.evaluate("""(() => {
            const t = document.querySelector('table.headline');
            if (!t) return null;
            const r = t.getBoundingClientRect();
            return {top: r.top + window.scrollY, bottom: r.bottom + window.scrollY};
        })()""")
        if headline is None:
            reasons.append("the report has no headline table (table.headline)")
        else:
            print(f"check_report: headline table at {headline['top']:.0f}-{headline['bottom']:.0f} px")
            if headline["bottom"] > HEADLINE_PIXELS:
                reasons.append(f"the headline table ends at {headline['bottom']:.0f} px, below the first "
                               f"{HEADLINE_PIXELS} px")
        state = tools.evaluate("""(() => {
            const cards = [...document.querySelectorAll('.replay')];
            return {cards: cards.length,
                    rendered: cards.filter(c => c.querySelector('canvas.replay-canvas[data-rendered="1"]')).length,
                    times: cards.map(c => c.querySelector('.replay-time').textContent)};
        })()""") or {}
        print(f"check_report: {state.get('cards')} players, {state.get('rendered')} rendered, "
              f"times {sorted(set(state.get('times', [])))}")
        if players is not None and state.get("cards") != players:
            reasons.append(f"{state.get('cards')} replay players, expected one per champion ({players})")
        if not state.get("cards") or state.get("rendered") != state.get("cards"):
            reasons.append(f"{state.get('rendered')} of {state.get('cards')} replay canvases were drawn")
        if any(t != "2.50 s" for t in state.get("times", [])):
            reasons.append(f"the players are not at t = 2.5 s: {state.get('times')}")
        rect = tools.evaluate("""(() => {
            const c = document.querySelector('canvas.replay-canvas');
            if (!c) return null;
            c.scrollIntoView();
            const r = c.getBoundingClientRect();
            return {x: r.left + window.scrollX, y: r.top + window.scrollY, width: r.width, height: r.height};
        })()""")
        time.sleep(0.3)  # let the scroll settle before the capture
        tools.call("Runtime.evaluate", expression="0")  # drain pending events
        reasons += console_errors(tools.events)
        if rect:
            shot = tools.call("Page.captureScreenshot", format="png", clip=dict(rect, scale=1))
            with open(screenshot, "wb") as f:
                f.write(base64.b64decode(shot["data"]))
            with open(page, encoding="utf-8") as f:
                surrogate = "<title>SURROGATE" in f.read(4096)
            shot_reasons, summary = check_screenshot(screenshot, surrogate)
            if surrogate:
                summary += " (SURROGATE report: torso only, no leg bodies)"
            print(f"check_report: screenshot {screenshot}: {summary}")
            reasons += shot_reasons
        else:
            reasons.append("no replay canvas to photograph")
        tools.call("Browser.close")
        if reasons:
            return fail(reasons)
        print("check_report: ok")
        return 0
    except Exception as error:  # the browser failed to start, the protocol broke
        return fail([f"{type(error).__name__}: {error}"])
    finally:
        if process is not None:
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        shutil.rmtree(profile, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
