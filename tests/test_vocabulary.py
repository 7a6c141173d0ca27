"""The book and the tool speak to their reader only: no tracker numbers, no "the issue", no review.

Scanned: every chapter source of ``_toc.yml``, ``stsbook --help`` and each ``stsbook COMMAND
--help``, and every docstring of ``src/stsbook`` (modules, classes, functions). The built HTML
gets the same scan in ``tests/browser/test_vocabulary.py``; the pattern lives in
``tests/browser/browserkit.py``.
"""
from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))

from browserkit import INTERNAL_VOCABULARY, internal_vocabulary, toc_docnames  # noqa: E402

from stsbook.cli import build_parser  # noqa: E402


@pytest.mark.parametrize("text", [
    "issue 11", "(issue 13)", "issues 11/12", "issue #12", "issue 11's hypothesis H2", "the issue's case",
    "The issue's rough estimates", "this issue", "review found both questionable", "a reviewer asked",
    "as reviewed", "Reviews", "a pull request"])
def test_the_pattern_finds_internal_vocabulary(text):
    assert INTERNAL_VOCABULARY.search(text)


@pytest.mark.parametrize("text", [
    "the solver issues a warning", "the code issues a note", "the issues of stability", "a preview",
    "tissue 11", "an overview"])
def test_the_pattern_leaves_ordinary_words_alone(text):
    assert not INTERNAL_VOCABULARY.search(text)


def test_chapter_sources():
    found = {}
    for doc in toc_docnames(ROOT / "_toc.yml"):
        path = ROOT / f"{doc}.md"
        if hits := internal_vocabulary(path.read_text(encoding="utf-8")):
            found[doc] = hits
    assert not found, found


def _help_texts():
    parser = build_parser()
    yield "stsbook --help", parser.format_help()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, command in sub.choices.items():
        yield f"stsbook {name} --help", command.format_help()


def test_cli_help():
    texts = dict(_help_texts())
    assert len(texts) > 5
    found = {k: hits for k, t in texts.items() if (hits := internal_vocabulary(t))}
    assert not found, found


def _docstrings(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            if doc := ast.get_docstring(node, clean=False):
                yield getattr(node, "name", "<module>"), doc


def test_package_docstrings():
    files = sorted((ROOT / "src" / "stsbook").rglob("*.py"))
    assert len(files) > 50
    found = {}
    for f in files:
        for name, doc in _docstrings(f):
            if hits := internal_vocabulary(doc):
                found[f"{f.relative_to(ROOT)}:{name}"] = hits
    assert not found, found
