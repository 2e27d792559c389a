"""Headless Chromium driven over the DevTools protocol on a pipe: one browser for many pages.

Started with ``--remote-debugging-pipe``, Chromium reads protocol commands
(JSON, each ended by a NUL byte) from its file descriptor 3 and writes answers
and events to descriptor 4.  That is all a test needs to open a page at a
given window width, run a script before the page's own, wait for it to load,
evaluate an expression in it and take a screenshot, without a
browser-automation package and without starting Chromium once per page
(a start costs seconds; a page, a fraction of one).
"""
from __future__ import annotations

import base64
import fcntl
import json
import os
import select
import subprocess
import time
from pathlib import Path

CHROMIUM = "/usr/bin/chromium"

#: Flags for a quiet, offline browser: no first-run work, no background connections,
#: and every host name unresolvable, so that a remote request fails and is seen.
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--hide-scrollbars",
         "--host-resolver-rules=MAP * ~NOTFOUND", "--remote-debugging-pipe")


class BrowserError(RuntimeError):
    """Chromium answered a command with an error, or did not answer in time."""


class Page:
    """One loaded page: evaluate expressions in it, photograph it; what it logged."""

    def __init__(self, browser: Browser, session: str):
        self._browser, self._session = browser, session
        self.console: list[str] = []  #: console errors and warnings, exceptions, failed loads

    def evaluate(self, expression: str, timeout: float = 60.0):
        """The value of a JavaScript expression (a promise is awaited), returned as JSON data."""
        answer = self._browser.command("Runtime.evaluate", {"expression": expression, "awaitPromise": True,
                                                            "returnByValue": True}, self._session, timeout)
        if "exceptionDetails" in answer:
            raise BrowserError(f"{expression[:60]}: {answer['exceptionDetails'].get('text')}")
        return answer["result"].get("value")

    def screenshot(self, path: Path, full_page: bool = False) -> Path:
        """Write a PNG of the window (or of the whole page) to ``path``."""
        params = {"format": "png", "captureBeyondViewport": full_page}
        if full_page:
            size = self._browser.command("Page.getLayoutMetrics", {}, self._session)["cssContentSize"]
            params["clip"] = {"x": 0, "y": 0, "width": size["width"], "height": size["height"], "scale": 1}
        data = self._browser.command("Page.captureScreenshot", params, self._session)["data"]
        Path(path).write_bytes(base64.b64decode(data))
        return Path(path)

    def close(self) -> None:
        self._browser.command("Target.closeTarget", {"targetId": self._session_target()})

    def _session_target(self) -> str:
        return self._browser.targets[self._session]


class Browser:
    """A headless Chromium process with its own empty profile in ``profile``."""

    def __init__(self, profile: Path, executable: str = CHROMIUM):
        to_browser_read, self._to_browser = os.pipe()
        self._from_browser, from_browser_write = os.pipe()

        def as_descriptors_3_and_4():
            # Chromium reads commands on descriptor 3 and answers on 4; copies above both
            # first, so that neither end is overwritten by the other's move.
            commands = fcntl.fcntl(to_browser_read, fcntl.F_DUPFD, 10)
            answers = fcntl.fcntl(from_browser_write, fcntl.F_DUPFD, 10)
            os.dup2(commands, 3)
            os.dup2(answers, 4)

        self._process = subprocess.Popen(
            [executable, *FLAGS, f"--user-data-dir={profile}", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            pass_fds=(3, 4), preexec_fn=as_descriptors_3_and_4)
        os.close(to_browser_read)
        os.close(from_browser_write)
        self._buffer, self._next_id, self._events = b"", 0, []
        self.targets: dict[str, str] = {}

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        """End the browser (its profile folder stays for the caller to remove)."""
        for handle in (self._to_browser, self._from_browser):
            try:
                os.close(handle)
            except OSError:
                pass
        self._process.kill()
        self._process.wait(timeout=30)

    def _send(self, message: dict) -> None:
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")

    def _receive(self, deadline: float) -> dict:
        while b"\0" not in self._buffer:
            if time.monotonic() > deadline:
                raise BrowserError("Chromium did not answer in time")
            ready, _, _ = select.select([self._from_browser], [], [], max(0.0, deadline - time.monotonic()))
            if ready:
                chunk = os.read(self._from_browser, 1 << 20)
                if not chunk:
                    raise BrowserError(f"Chromium closed its pipe (exit code {self._process.poll()})")
                self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def command(self, method: str, params: dict, session: str | None = None, timeout: float = 60.0) -> dict:
        """Send one command and return its result; events that arrive meanwhile are kept."""
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params}
        if session is not None:
            message["sessionId"] = session
        self._send(message)
        deadline = time.monotonic() + timeout
        while True:
            answer = self._receive(deadline)
            if answer.get("id") == self._next_id:
                if "error" in answer:
                    raise BrowserError(f"{method}: {answer['error'].get('message')}")
                return answer.get("result", {})
            self._events.append(answer)

    def _wait_for(self, method: str, session: str, timeout: float) -> dict:
        deadline = time.monotonic() + timeout
        while True:
            for index, event in enumerate(self._events):
                if event.get("method") == method and event.get("sessionId") == session:
                    return self._events.pop(index)
            self._events.append(self._receive(deadline))

    def _drain(self, session: str, page: Page) -> None:
        """Move the session's log events into ``page.console``; drop the rest of its events."""
        kept = []
        for event in self._events:
            if event.get("sessionId") != session:
                kept.append(event)
                continue
            params = event.get("params", {})
            if event.get("method") == "Runtime.exceptionThrown":
                details = params.get("exceptionDetails", {})
                page.console.append("Uncaught " + str(details.get("exception", {}).get("description")
                                                      or details.get("text")))
            elif event.get("method") == "Runtime.consoleAPICalled" and params.get("type") in ("error", "warning"):
                page.console.append(params["type"] + ": " + " ".join(str(arg.get("value", arg.get("description")))
                                                                   for arg in params.get("args", [])))
            elif event.get("method") == "Log.entryAdded" and params["entry"].get("level") in ("error", "warning"):
                page.console.append(params["entry"]["level"] + ": " + params["entry"].get("text", ""))
        self._events = kept

    def open(self, url: str, width: int, height: int = 900, before_load: str | None = None,
             timeout: float = 60.0) -> Page:
        """Open ``url`` in a new tab of a window ``width`` x ``height`` CSS px, once it has loaded.

        ``before_load`` is a script run in the page before any of its own.
        A width below 600 px is emulated as a phone (touch, mobile viewport,
        device pixel ratio 3).
        """
        target = self.command("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.command("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        self.targets[session] = target
        page = Page(self, session)
        mobile = width < 600
        for method, params in (("Page.enable", {}), ("Runtime.enable", {}), ("Log.enable", {}),
                               ("Emulation.setDeviceMetricsOverride",
                                {"width": width, "height": height, "deviceScaleFactor": 3 if mobile else 1,
                                 "mobile": mobile})):
            self.command(method, params, session)
        if before_load:
            self.command("Page.addScriptToEvaluateOnNewDocument", {"source": before_load}, session)
        self.command("Page.navigate", {"url": url}, session)
        self._wait_for("Page.loadEventFired", session, timeout)
        self._drain(session, page)
        return page

    def collect_console(self, page: Page) -> list[str]:
        """Everything ``page`` logged so far (also what it logged after loading)."""
        self._drain(page._session, page)
        return page.console


def photograph(html_root: Path, pages, out: Path, widths=(1280, 390)) -> list[Path]:
    """Full-page screenshots of ``pages`` (paths under ``html_root``) at each width, into ``out``."""
    import tempfile

    out.mkdir(parents=True, exist_ok=True)
    shots = []
    with tempfile.TemporaryDirectory() as profile, Browser(Path(profile)) as browser:
        for page in pages:
            for width in widths:
                opened = browser.open((html_root / page).as_uri(), width)
                shots.append(opened.screenshot(out / f"{page.replace('/', '_').removesuffix('.html')}-{width}.png",
                                               full_page=True))
                opened.close()
    return shots


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description="Photograph pages of a built book for a human look, "
                                                 "1280 px wide and as a 390 px phone.")
    parser.add_argument("html", type=Path, help="the built book's HTML folder, e.g. _build/html")
    parser.add_argument("out", type=Path, help="a folder for the PNG files")
    parser.add_argument("pages", nargs="*", default=["book/intro.html"], help="pages, relative to HTML")
    arguments = parser.parse_args()
    for shot in photograph(arguments.html.resolve(), arguments.pages, arguments.out):
        print(shot)
