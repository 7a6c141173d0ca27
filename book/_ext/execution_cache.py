"""Sphinx extension: execute a chapter only when its code or the package it imports has changed.

myst-nb's ``cache`` mode (jupyter-cache) keys each chapter's stored outputs on the chapter's own
code cells, so an edit of ``src/stsbook`` alone would leave every chapter showing old outputs
(myst-nb does not track the modules a chapter imports). Here the cache lives in a folder named after a hash of everything the
outputs depend on besides the chapter's code, :func:`execution_key`:

* the package's sources and data (``src/stsbook``),
* the pinned environment (``requirements.txt``), and
* the environment variable that asks the kernels for phone renderings (``phone_figures.py``).

A new key starts an empty cache (older keys' folders are deleted), and Sphinx re-reads every
chapter when the key or this folder's extensions have changed since the last build
(``env-get-outdated``). So ``make book`` re-executes what changed and nothing else, and a build
after a package edit is a full one. ``execute_chapters.py`` fills the same cache in parallel
before the build.
"""
from __future__ import annotations

import hashlib
import posixpath
import re
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: what the executed outputs depend on besides a chapter's own code
EXECUTION_INPUTS = ("src/stsbook", "requirements.txt")
#: what the rendered pages depend on besides the chapters and the outputs (the book's extensions)
RENDER_INPUTS = ("book/_ext",)


def _digest(paths, extra=""):
    h = hashlib.sha256(extra.encode())
    for top in paths:
        top = ROOT / top
        files = [top] if top.is_file() else sorted(p for p in top.rglob("*")
                                                   if p.is_file() and "__pycache__" not in p.parts)
        for f in files:
            h.update(str(f.relative_to(ROOT)).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


def execution_key():
    """A hash of the package sources and data, the pins and the phone-rendering switch.

    Returns
    -------
    str
        Hex SHA-256; it changes whenever an executed chapter's outputs could.
    """
    import os

    from stsbook.figures.web import PHONE_ENV

    return _digest(EXECUTION_INPUTS, extra=f"{PHONE_ENV}={os.environ.get(PHONE_ENV)}")


def cache_path(outdir):
    """The jupyter-cache folder of the current :func:`execution_key`; older keys' folders go.

    Parameters
    ----------
    outdir : path-like
        The HTML output folder (``_build/html``); the caches live beside it.

    Returns
    -------
    pathlib.Path
        ``<outdir>/../.jupyter_cache/<first 16 hex digits of the key>``.
    """
    key = execution_key()
    base = Path(outdir).parent / ".jupyter_cache"
    if base.is_dir():
        for old in base.iterdir():
            if old.name != key[:16]:
                shutil.rmtree(old, ignore_errors=True)
    return base / key[:16]


def _configure(app, config):
    config.nb_execution_cache_path = str(cache_path(app.outdir))
    app.stsbook_build_key = execution_key() + _digest(RENDER_INPUTS)


#: a cross-document glue paste, ``{glue:text}`findings.md::finding-eq19``` -> ``findings``
_PASTE = re.compile(r"\{glue(?::\w+)?\}`([^`:]+?)\.(?:md|ipynb)::")


def pasting_docs(sources, docs):
    """The documents whose text pastes a glued value from one of ``docs``.

    Sphinx re-writes a page only when its own source changed, so a page that pastes from a
    changed page (the landing page and the conclusions paste the findings' sentences) must be
    named outdated too, or it keeps the old text.

    Parameters
    ----------
    sources : dict
        docname -> source text.
    docs : set of str
        The changed docnames.

    Returns
    -------
    set of str
    """
    out = set()
    for name, text in sources.items():
        for path in _PASTE.findall(text):
            if posixpath.normpath(posixpath.join(posixpath.dirname(name), path)) in docs:
                out.add(name)
    return out - set(docs)


def _outdated(app, env, added, changed, removed):
    if getattr(env, "stsbook_build_key", None) == app.stsbook_build_key:
        touched = set(added) | set(changed)
        if not touched:
            return []
        sources = {d: Path(env.doc2path(d)).read_text(encoding="utf-8") for d in env.found_docs}
        return sorted(pasting_docs(sources, touched))
    env.stsbook_build_key = app.stsbook_build_key
    return sorted(env.found_docs - set(added) - set(changed) - set(removed))


def setup(app):
    # after phone_figures (listed before this in _config.yml) has set the phone switch
    app.connect("config-inited", _configure, priority=900)
    app.connect("env-get-outdated", _outdated)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
