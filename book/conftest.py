"""``pytest --nbval-lax book``: nbval over the chapters (MyST Markdown, ``_ext/nbval_chapters.py``).

The kernels start without the phone renderings (``STSBOOK_PHONE_LAYOUTS`` unset): those are drawn
for the built book only, and nbval compares no figure.
"""
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent / "_ext"))

from nbval_chapters import pytest_collect_file  # noqa: E402,F401

os.environ.pop("STSBOOK_PHONE_LAYOUTS", None)
