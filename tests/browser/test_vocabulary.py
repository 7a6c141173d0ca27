"""The built book speaks to its reader only: no tracker numbers, no "the issue", no review.

A plain scan of the text content of every page under ``_build/html`` (scripts and styles left
out); no browser is needed. The chapter sources, the CLI help and the package docstrings get the
same scan in ``tests/test_vocabulary.py``.
"""
from __future__ import annotations

from browserkit import HTML_DIR, internal_vocabulary, text_of


def test_built_pages_use_no_internal_vocabulary(built_book):
    pages = sorted(HTML_DIR.rglob("*.html"))
    assert pages, f"no HTML pages under {HTML_DIR}"
    found = {str(p.relative_to(HTML_DIR)): hits for p in pages if (hits := internal_vocabulary(text_of(p)))}
    assert not found, f"internal vocabulary in the built book: {found}"
