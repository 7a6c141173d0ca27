"""Execute book chapters and store the output of each checked cell in the chapter itself.

Usage: ``.venv/bin/python book/_ext/store_checked_outputs.py book/<chapter>.md ...``

A chapter keeps no outputs, except that each cell marked ``# NBVAL_CHECK_OUTPUT`` stores its
printed text (short, rounded numbers) in its metadata under ``checked-output``; nbval
(``pytest --nbval-lax book``, ``book/conftest.py``) compares a fresh run with that text. Run this
after an intended change of a checked result and commit the diff. See ``chapters.py``.
"""
from __future__ import annotations

import sys

import chapters

if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: store_checked_outputs.py book/CHAPTER.md ...")
    for p in sys.argv[1:]:
        if not chapters.is_chapter(p):
            sys.exit(f"{p}: not a chapter (a MyST Markdown notebook of book/)")
        print(f"{p}: stored {chapters.store(p)} checked output cell(s)")
