"""pytest plugin: nbval over the book's chapters, which are MyST Markdown notebooks (``chapters.py``).

With ``--nbval`` or ``--nbval-lax``, a chapter (``book/<name>.md`` with a kernel in its header) is
collected as nbval collects an ``.ipynb``: one test per code cell, run in order in one kernel, and
the cells marked ``# NBVAL_CHECK_OUTPUT`` compared with the text the chapter stores for them.
``book/conftest.py`` loads it for ``pytest --nbval-lax book``; elsewhere ``-p nbval_chapters``
with this folder on the path.
"""
from __future__ import annotations

from types import SimpleNamespace
from unittest import mock

import nbval.plugin

import chapters


class Chapter(nbval.plugin.IPyNbFile):
    """nbval's notebook collector, reading a MyST Markdown chapter with its checked outputs."""

    def collect(self):
        nb = chapters.notebook(self.path)
        # nbval reads the file with nbformat.read; it gets the chapter as a notebook instead
        with mock.patch.object(nbval.plugin, "nbformat", SimpleNamespace(read=lambda *args, **kwargs: nb)):
            items = list(super().collect())
        yield from items


def pytest_collect_file(file_path, parent):
    """Collect a chapter as a notebook when nbval is on (nbval itself collects ``.ipynb`` files)."""
    opt = parent.config.option
    if (opt.nbval or opt.nbval_lax) and chapters.is_chapter(file_path):
        return Chapter.from_parent(parent, path=file_path)
