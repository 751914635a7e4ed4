"""Pages looked at in a real browser: headless Chromium driven over its DevTools protocol.

`open_pages(urls)` loads each page and returns, for each, the console errors, uncaught
exceptions, failed loads and images that did not display. Debian's `chromium` and
`python3-websocket` are all it needs.
"""
import contextlib
import functools
import http.server
import json
import os
import pathlib
import shutil
import signal
import subprocess
import tempfile
import threading
import time

import websocket  # python3-websocket

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

# Every <img> loaded and drawn with a size; the page's own errors are collected as events.
BROKEN_IMAGES = ("Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0 && "
                 "i.getBoundingClientRect().width > 0)).map(i => i.src || '(an image without src)')")


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def served(folder):
    """An HTTP server on a free local port for the files of folder (pages as a web server gives them)."""
    handler = functools.partial(QuietHandler, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


class Browser:
    def __init__(self):
        self.profile = tempfile.mkdtemp(prefix="creepdem-chromium-")
        self.process = subprocess.Popen(
            [CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-extensions",
             "--disable-background-networking", "--remote-debugging-port=0", "--remote-allow-origins=*",
             f"--user-data-dir={self.profile}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, process_group=0)
        port_file = pathlib.Path(self.profile) / "DevToolsActivePort"
        for _ in range(300):
            if port_file.exists() and len(port_file.read_text().split()) >= 2:
                break
            if self.process.poll() is not None:
                raise RuntimeError(f"chromium exited with code {self.process.returncode} before it listened")
            time.sleep(0.1)
        else:
            raise RuntimeError("chromium did not open its DevTools port within 30 s")
        port, path = port_file.read_text().split()[:2]
        self.socket = websocket.create_connection(f"ws://127.0.0.1:{port}{path}", timeout=30,
                                                  suppress_origin=True)
        self.next_id = 0
        self.events = []
        target = self.call("Target.createTarget", url="about:blank")["targetId"]
        self.page = self.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.call(f"{domain}.enable", on_page=True)

    def call(self, method, on_page=False, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if on_page:
            message["sessionId"] = self.page
        self.socket.send(json.dumps(message))
        while True:
            reply = json.loads(self.socket.recv())
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.socket.settimeout(max(0.05, end - time.monotonic()))
            try:
                event = json.loads(self.socket.recv())
            except websocket.WebSocketTimeoutException:
                break
            self.events.append(event)
            if event.get("method") == method:
                return True
        self.socket.settimeout(30)
        return False

    def settle(self, seconds):
        self.wait_for("(none)", seconds)  # collect what the page logs just after it loaded

    def look_at(self, url):
        """What went wrong on the page at url: a list of messages, empty if nothing did."""
        self.events = []
        self.call("Page.navigate", on_page=True, url=url)
        faults = [] if self.wait_for("Page.loadEventFired", 30) else ["the page did not finish loading in 30 s"]
        self.settle(0.5)
        for event in self.events:
            method, params = event.get("method"), event.get("params", {})
            if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                faults.append("console error: " + " ".join(str(a.get("value", a.get("description", "")))
                                                          for a in params.get("args", [])))
            elif method == "Runtime.exceptionThrown":
                details = params.get("exceptionDetails", {})
                faults.append("exception: " + details.get("exception", {}).get("description", details.get("text", "")))
            elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
                entry = params["entry"]
                faults.append(f"log error: {entry.get('text')} {entry.get('url', '')}".strip())
            elif method == "Network.loadingFailed" and not params.get("canceled"):
                faults.append(f"failed load: {params.get('errorText')} ({params.get('type')})")
        broken = self.call("Runtime.evaluate", on_page=True, expression=BROKEN_IMAGES, returnByValue=True)
        faults += [f"image not displayed: {src}" for src in broken["result"].get("value", [])]
        images = self.call("Runtime.evaluate", on_page=True, expression="document.images.length", returnByValue=True)
        return faults, images["result"].get("value", 0)

    def close(self):
        # The browser and its helper processes (one process group), then its profile, which the
        # helpers may still be writing into as they exit.
        with contextlib.suppress(Exception):
            self.call("Browser.close")
        with contextlib.suppress(Exception):
            self.socket.close()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
        with contextlib.suppress(ProcessLookupError):
            os.killpg(self.process.pid, signal.SIGKILL)
        self.process.wait()
        for _ in range(50):
            shutil.rmtree(self.profile, ignore_errors=True)
            if not os.path.exists(self.profile):
                break
            time.sleep(0.1)


def open_pages(urls):
    """{url: (faults, image count)} for each page, in one browser."""
    browser = Browser()
    try:
        return {url: browser.look_at(url) for url in urls}
    finally:
        browser.close()
