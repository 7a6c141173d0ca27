"""Helpers of the browser tests: the table of contents, the built HTML, its widget state, servers.

Nothing here imports playwright, so the pure-Python parts can be read (and reused) on their own.
"""
from __future__ import annotations

import base64
import contextlib
import copy
import functools
import hashlib
import html.parser
import http.server
import json
import os
import re
import signal
import socket
import subprocess
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import urlsplit

import yaml

REPO = Path(__file__).resolve().parents[2]
#: The book tested: this repository, or a copy of it named by STSBOOK_BOOK_DIR (e.g. a scratch build).
BOOK_DIR = Path(os.environ.get("STSBOOK_BOOK_DIR", REPO)).resolve()
HTML_DIR = BOOK_DIR / "_build" / "html"
SCREENSHOT_DIR = BOOK_DIR / "_build" / "screenshots"
TOC = BOOK_DIR / "_toc.yml"

#: Debian's chromium; never a browser downloaded by playwright.
CHROMIUM = os.environ.get("STSBOOK_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
MISSING_CHROMIUM = (f"chromium is missing: the browser tests drive Debian's chromium at {CHROMIUM}; "
                    "install it with `apt-get install -y chromium` (never `playwright install`)")

LOCAL_HOST = "127.0.0.1"


# ----------------------------------------------------------------------------- table of contents


def toc_docnames(toc_path=TOC):
    """Docnames of every page of a jb-book ``_toc.yml``, root first, in reading order."""
    toc = yaml.safe_load(Path(toc_path).read_text())
    if toc.get("format") != "jb-book":
        raise ValueError(f"_toc.yml format must be jb-book (got {toc.get('format')!r})")
    names = [_strip_ext(toc["root"])]

    def walk(entries):
        for entry in entries or ():
            if "file" in entry:
                names.append(_strip_ext(entry["file"]))
            elif "glob" in entry:
                raise ValueError("glob entries in _toc.yml are not supported by the browser tests")
            walk(entry.get("sections"))

    for part in toc.get("parts") or ():
        walk(part.get("chapters"))
    walk(toc.get("chapters"))
    return names


def _strip_ext(name):
    return re.sub(r"\.(md|ipynb|rst)$", "", str(name))


def html_path(docname):
    return HTML_DIR / f"{docname}.html"


# ----------------------------------------------------------------------------- HTML parsing


class _Anchors(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids = set()

    def handle_starttag(self, tag, attrs):
        for key, value in attrs:
            if key == "id" or (tag == "a" and key == "name"):
                if value:
                    self.ids.add(value)


@functools.lru_cache(maxsize=None)
def anchors_of(path):
    """All ``id`` (and ``<a name>``) values of a static HTML file."""
    p = _Anchors()
    p.feed(Path(path).read_text(encoding="utf-8", errors="replace"))
    return frozenset(p.ids)


class _Text(html.parser.HTMLParser):
    """The text a reader sees: character data outside ``<script>``, ``<style>`` and ``<template>``."""

    _HIDDEN = {"script", "style", "template"}

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.parts, self._hidden = [], 0

    def handle_starttag(self, tag, attrs):
        self._hidden += tag in self._HIDDEN

    def handle_endtag(self, tag):
        self._hidden -= tag in self._HIDDEN and self._hidden > 0

    def handle_data(self, data):
        if not self._hidden:
            self.parts.append(data)


def text_of(path):
    """The text content of a static HTML file, whitespace runs collapsed to one space."""
    p = _Text()
    p.feed(Path(path).read_text(encoding="utf-8", errors="replace"))
    return re.sub(r"\s+", " ", " ".join(p.parts))


#: Words about how the work was organised, which a reader of the book must never meet: tracker
#: numbers ("issue 11", "issues 11/12", "issue #13"), "the issue" / "this issue" (not "issues a
#: warning", "the code issues"), and review ("review found", "reviewer", not "preview").
INTERNAL_VOCABULARY = re.compile(
    r"\bissues?\s*(?:#\s*)?\d+"
    r"|\b(?:the|this|that)\s+issue\b(?!s)"
    r"|\breview(?:s|ed|ers?|ing)?\b"
    r"|\bpull\s+requests?\b",
    re.IGNORECASE)


def internal_vocabulary(text):
    """Every match of :data:`INTERNAL_VOCABULARY` in ``text``, with 40 characters of context."""
    return [text[max(m.start() - 40, 0):m.end() + 40] for m in INTERNAL_VOCABULARY.finditer(text)]


_STATE = re.compile(r'<script type="application/vnd\.jupyter\.widget-state\+json">(.*?)</script>', re.S)
_VIEW = re.compile(r'<script type="application/vnd\.jupyter\.widget-view\+json">(.*?)</script>', re.S)


def widget_state(html_text):
    """The embedded ipywidgets state ``{model_id: {"model_name", "state", "buffers"}}`` of a page."""
    states = {}
    for m in _STATE.finditer(html_text):
        states.update(json.loads(m.group(1))["state"])
    return states


def widget_views(html_text):
    """Model ids of the displayed (top-level) widget views of a page, in page order."""
    return [json.loads(m.group(1))["model_id"] for m in _VIEW.finditer(html_text)]


def _ref(value):
    return value[len("IPY_MODEL_"):] if isinstance(value, str) and value.startswith("IPY_MODEL_") else None


def _buffer_bytes(model, name, base=None):
    """A model's binary buffer: embedded (base64, hex) or, encoding "url", a file relative to
    the page (``base``: its directory), as book/_ext/reader_pages.py writes image frames."""
    for buf in model.get("buffers") or ():
        if buf["path"] == [name]:
            if buf.get("encoding") == "url":
                if base is None:
                    raise ValueError("a buffer stored as a URL needs the page's directory")
                return (Path(base) / buf["data"]).read_bytes()
            if buf.get("encoding") == "base64":
                return base64.b64decode(buf["data"])
            if buf.get("encoding") == "hex":
                return bytes.fromhex(buf["data"])
            raise ValueError(f"unknown buffer encoding {buf.get('encoding')!r}")
    return None


@dataclass(frozen=True)
class FrameExplorer:
    """A kernel-free explorer: a slider jslinked to a Stack of pre-rendered Image frames.

    ``slider_path`` and ``stack_path`` are child-index paths from the displayed root view,
    so the browser can find the matching DOM elements; ``frame_sha256[i]`` is the PNG the
    stack shows when the slider sits at index ``i``.
    """
    docname: str
    ordinal: int
    root_id: str
    slider_id: str
    stack_id: str
    slider_path: tuple
    stack_path: tuple
    labels: tuple
    initial_index: int
    frame_sha256: tuple
    description: str = ""
    #: the phone frame set's stack that the same slider moves (stsbook.explorers.base: shown
    #: instead of this one under the phone media query), and its frames; empty without one
    phone_stack_id: str = ""
    phone_frame_sha256: tuple = ()

    @property
    def test_id(self):
        return f"{self.docname}#{self.ordinal}"


def _paths(state, root):
    """Map model id -> child-index path from ``root`` for every model under it (depth first)."""
    out = {}

    def walk(mid, path):
        if mid in out or mid not in state:
            return
        out[mid] = path
        for i, child in enumerate(state[mid]["state"].get("children") or ()):
            walk(_ref(child), path + (i,))

    walk(root, ())
    return out


def _shown_at_load(state, root, path):
    """True when every Stack above ``path`` (child indices from ``root``) selects that child."""
    mid = root
    for i in path:
        model = state[mid]
        if model["model_name"] == "StackModel" and model["state"].get("selected_index") not in (None, i):
            return False
        mid = _ref(model["state"]["children"][i])
    return True


def _frame_set(state, root, path):
    """(kind, path of the set's stack) of the frame set holding the model at ``path``: the
    nearest model on the way from ``root`` whose CSS class is ``stsbook-wide-frames`` or
    ``stsbook-phone-frames``; (None, None) outside any set."""
    mid, found = root, (None, None)
    for depth in range(len(path) + 1):
        classes = state[mid]["state"].get("_dom_classes") or ()
        for kind in ("wide", "phone"):
            if f"stsbook-{kind}-frames" in classes:
                found = (kind, path[:depth])
        if depth < len(path):
            mid = _ref(state[mid]["state"]["children"][path[depth]])
    return found


def _frame_hashes(state, kid, docname, base):
    """SHA-256 of each Image frame of the Stack ``kid``."""
    frames = []
    for child in state[kid]["state"]["children"]:
        img = state[_ref(child)]
        if img["model_name"] != "ImageModel":
            raise ValueError(f"{docname}: stack {kid} holds a {img['model_name']}, not an Image")
        data = _buffer_bytes(img, "value", base)
        if data is None:
            raise ValueError(f"{docname}: image {_ref(child)} has no embedded value")
        frames.append(hashlib.sha256(data).hexdigest())
    return tuple(frames)


def frame_explorers(docname, html_text):
    """Every slider -> Stack jslink under a displayed view of the page, as :class:`FrameExplorer`.

    A stack of the phone frame set is not an explorer of its own: it is the ``phone_*`` part of
    the wide stack that the same slider moves at the same place in the wide set."""
    state = widget_state(html_text)
    found = []
    for root in widget_views(html_text):
        paths = _paths(state, root)
        linked = []
        for mid, model in state.items():
            if model["model_name"] not in ("LinkModel", "DirectionalLinkModel"):
                continue
            src, tgt = model["state"].get("source"), model["state"].get("target")
            ends = [(_ref(src[0]), src[1]), (_ref(tgt[0]), tgt[1])]
            slider = [e for e in ends if e[0] in paths and "Slider" in state[e[0]]["model_name"]]
            stack = [e for e in ends if e[0] in paths and state[e[0]]["model_name"] == "StackModel"
                     and e[1] == "selected_index"]
            if slider and stack:
                linked.append((slider[0], stack[0][0]))
        phone = {}
        for (sid, _), kid in linked:
            kind, set_path = _frame_set(state, root, paths[kid])
            if kind == "phone":  # keyed by the slider, the set's parent and the place in the set
                phone[(sid, set_path[:-1], paths[kid][len(set_path):])] = kid
        for (sid, sattr), kid in linked:
            children = [state[_ref(c)]["model_name"] for c in state[kid]["state"]["children"]]
            kind, set_path = _frame_set(state, root, paths[kid])
            if kind == "phone":
                continue  # the phone frame set of an explorer, shown instead on a phone only
            if "StackModel" in children or not _shown_at_load(state, root, paths[kid]):
                # an outer stack of stacks, or an inner stack hidden by it at load: the frames
                # this slider moves through are tested through the inner stack that is shown
                continue
            if sattr != "index":
                raise ValueError(f"{docname}: slider {sid} is linked by {sattr!r}; expected 'index'")
            s = state[sid]["state"]
            labels = tuple(s.get("_options_labels") or ())
            base = html_path(docname).parent
            twin = (phone.get((sid, set_path[:-1], paths[kid][len(set_path):]), "") if kind == "wide"
                    else "")
            found.append(FrameExplorer(docname, len(found), root, sid, kid, paths[sid], paths[kid], labels,
                                       int(s.get("index", 0)), _frame_hashes(state, kid, docname, base),
                                       str(s.get("description") or ""), twin,
                                       _frame_hashes(state, twin, docname, base) if twin else ()))
    return found


def static_sliders(html_text):
    """(model_id, model_name, linked) of every slider under a displayed view of the page."""
    state = widget_state(html_text)
    linked = set()
    for model in state.values():
        if model["model_name"] in ("LinkModel", "DirectionalLinkModel"):
            for end in (model["state"].get("source"), model["state"].get("target")):
                if end:
                    linked.add(_ref(end[0]))
    out = []
    for root in widget_views(html_text):
        for mid in _paths(state, root):
            name = state[mid]["model_name"]
            if "Slider" in name and not name.endswith("StyleModel"):
                out.append((mid, name, mid in linked))
    return out


# ----------------------------------------------------------------------------- page log


class PageLog:
    """Everything a page did that a test may object to: errors, failed loads, requests."""

    def __init__(self, allowed_offsite=None):
        self.console_errors = []
        self.page_errors = []
        self.bad_responses = []
        self.failed_requests = []
        self.requests = []
        self.offsite = []
        self.websockets = []
        self.fulfilled = []
        #: URL -> bytes received (headers + body) of every finished http(s) request
        self.transferred = {}
        #: requests made that have neither finished nor failed yet
        self.pending = set()
        #: off-host URL prefix -> (content type, body) served locally instead of the network
        self.allowed_offsite = dict(allowed_offsite or {})

    def attach(self, page):
        page.on("console", self._console)
        page.on("pageerror", lambda e: self.page_errors.append(f"{e.name}: {e.message}"))
        page.on("request", self.pending.add)
        page.on("response", self._response)
        page.on("requestfailed", self._failed)
        page.on("requestfinished", self._finished)
        page.on("websocket", lambda ws: self.websockets.append(ws.url))
        page.route("**/*", self._route)
        return page

    def _console(self, msg):
        if msg.type == "error":
            loc = msg.location or {}
            self.console_errors.append(f"{msg.text} [{loc.get('url', '')}:{loc.get('lineNumber', '')}]")

    def _response(self, resp):
        if resp.status >= 400:
            self.bad_responses.append(f"HTTP {resp.status} {resp.url}")

    def _failed(self, req):
        self.pending.discard(req)
        if req.url not in self.offsite:
            self.failed_requests.append(f"{req.failure} {req.url}")

    def _finished(self, req):
        self.pending.discard(req)
        if urlsplit(req.url).scheme not in ("http", "https"):
            return  # blob: and data: URLs are in memory, not transfers
        try:
            sizes = req.sizes()
        except Exception:  # the page closed under us: the request is not part of the load
            return
        self.transferred[req.url] = (sizes["responseHeadersSize"] + sizes["responseBodySize"])

    def snapshot(self):
        """A copy of what was recorded so far, which the page's later events leave alone."""
        snap = copy.copy(self)
        vars(snap).update({k: type(v)(v) for k, v in vars(self).items() if isinstance(v, (list, dict, set))})
        return snap

    def wait_settled(self, page, timeout=10.0):
        """Wait until every request the page made so far has finished or failed (or ``timeout``
        seconds have passed): a condition, unlike playwright's "networkidle", which also waits
        for half a second without a request."""
        deadline = time.monotonic() + timeout
        while self.pending and time.monotonic() < deadline:
            page.wait_for_timeout(25)

    def transfer_bytes(self):
        """Total bytes the page received over the network (headers and bodies)."""
        return sum(self.transferred.values())

    def _route(self, route):
        url = route.request.url
        self.requests.append(url)
        parts = urlsplit(url)
        if parts.scheme in ("http", "https", "ws", "wss") and parts.hostname != LOCAL_HOST:
            for prefix, (ctype, body) in self.allowed_offsite.items():
                if url.startswith(prefix):
                    self.fulfilled.append(url)
                    route.fulfill(status=200, content_type=ctype, body=body)
                    return
            self.offsite.append(url)
            route.abort("blockedbyclient")
            return
        route.continue_()

    def offsite_websockets(self):
        return [u for u in self.websockets if urlsplit(u).hostname != LOCAL_HOST]

    def errors(self):
        """Page errors, console errors and failed loads, each failed URL reported once."""
        bad_urls = {b.split(" ", 2)[2] for b in self.bad_responses}
        console = [c for c in self.console_errors
                   if not (c.startswith("Failed to load resource") and
                           any(u in c for u in bad_urls | set(self.offsite)))]
        failed = [f for f in self.failed_requests if f.split(" ", 1)[-1] not in bad_urls]
        return self.page_errors + console + self.bad_responses + failed


# ----------------------------------------------------------------------------- servers


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def static_server(directory):
    """Serve ``directory`` on 127.0.0.1 (free port) from a thread; yields the base URL."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    server = http.server.ThreadingHTTPServer((LOCAL_HOST, 0), handler)
    thread = threading.Thread(target=server.serve_forever, name="book-http", daemon=True)
    thread.start()
    try:
        yield f"http://{LOCAL_HOST}:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()
        thread.join(10)


def free_port():
    with socket.socket() as s:
        s.bind((LOCAL_HOST, 0))
        return s.getsockname()[1]


def wait_for_port(port, proc, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"server exited with code {proc.returncode} before listening on {port}")
        with socket.socket() as s:
            if s.connect_ex((LOCAL_HOST, port)) == 0:
                return
        time.sleep(0.2)
    raise RuntimeError(f"server did not listen on {LOCAL_HOST}:{port} within {timeout} s")


def port_open(port):
    with socket.socket() as s:
        return s.connect_ex((LOCAL_HOST, port)) == 0


def descendants(pid):
    """Pids of all live descendants of ``pid`` (from /proc)."""
    children = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        children.setdefault(int(fields[1]), []).append(int(entry.name))
    out, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), ()):
            out.append(child)
            todo.append(child)
    return out


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie is dead for our purposes
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def stop_process_tree(proc, grace=15.0):
    """Stop a server started with ``start_new_session=True`` and everything it spawned.

    SIGTERM to its process group (a Jupyter server then shuts its kernels down), then
    SIGKILL to whatever is left, including kernels that run in sessions of their own.
    Returns the pids that could not be stopped (empty when all is well).
    """
    tree = [proc.pid] + descendants(proc.pid)
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGTERM)
    try:
        proc.wait(grace)
    except subprocess.TimeoutExpired:
        pass
    deadline = time.monotonic() + grace
    while time.monotonic() < deadline and any(_alive(p) for p in tree[1:]):
        time.sleep(0.2)
    for pid in tree:
        if _alive(pid):
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(os.getpgid(pid), signal.SIGKILL)
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
    with contextlib.suppress(subprocess.TimeoutExpired):
        proc.wait(5)
    time.sleep(0.2)
    return [p for p in tree if _alive(p)]


# ----------------------------------------------------------------------------- numbers


_NUM = re.compile(r"[-+−]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def parse_numbers(text):
    """All decimal numbers in a displayed string (accepts the Unicode minus sign)."""
    return [float(m.replace("−", "-")) for m in _NUM.findall(text)]


def half_unit(token):
    """Half a unit in the last displayed digit of a number as printed (e.g. '0.0102329' -> 5e-8)."""
    t = token.strip().replace("−", "-").lstrip("+-")
    mant, _, exp = t.lower().partition("e")
    exp = int(exp) if exp else 0
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return 0.5 * 10.0 ** (exp - decimals)
