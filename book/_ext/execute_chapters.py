"""Execute the book's chapters into the build's cache, two at a time, before Sphinx reads them.

Usage: ``.venv/bin/python book/_ext/execute_chapters.py`` (``make book`` runs it first).

Sphinx reads, and myst-nb would execute, one chapter after the other. This fills the same
jupyter-cache (the folder :mod:`execution_cache` names after the package sources) with
jupyter-cache's own parallel executor, one kernel per core, so that the build that follows
finds every chapter executed. Only chapters whose code or package changed are executed; the
others are matched in the cache and skipped. A chapter that fails is reported here and
executed again by the build, which then shows its error in context.
"""
from __future__ import annotations

import logging
import os
import sys
from pathlib import Path

import yaml
from jupyter_cache import get_cache
from jupyter_cache.executors import load_executor

import chapters
import execution_cache
from stsbook.figures.web import PHONE_ENV

ROOT = execution_cache.ROOT


def toc_chapters():
    """The chapters listed in ``_toc.yml`` (MyST Markdown notebooks), in the book's order."""
    def files(node):
        if isinstance(node, dict):
            if "file" in node:
                yield node["file"]
            for value in node.values():
                yield from files(value)
        elif isinstance(node, list):
            for value in node:
                yield from files(value)

    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    paths = [ROOT / f"{name}.md" for name in [toc["root"], *files(toc["parts"])]]
    return [p for p in paths if p.is_file() and chapters.is_chapter(p)]


def main():
    os.environ[PHONE_ENV] = "1"  # as in the book build (phone_figures.py): the pages serve them
    timeout = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))["execute"]["timeout"]
    cache = get_cache(str(execution_cache.cache_path(ROOT / "_build" / "html")))
    for path in toc_chapters():
        cache.add_nb_to_project(str(path), read_data={"name": "myst_nb_md", "type": "plugin"})
    logger = logging.getLogger("execute_chapters")
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    result = load_executor("local-parallel", cache, logger=logger).run_and_cache(timeout=timeout)
    for uri in result.succeeded:
        print(f"executed {Path(uri).relative_to(ROOT)}")
    failed = result.excepted + result.errored
    for uri in failed:
        print(f"FAILED {Path(uri).relative_to(ROOT)} (the build executes it again and shows the error)",
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
