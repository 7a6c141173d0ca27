"""The findings are stated once, on book/findings.md, and pasted word for word elsewhere.

findings.md defines each finding's sentence in its ``FINDINGS`` dictionary and glues it as
``finding-<key>``; the landing page (book/intro.md) and the conclusions paste the sentences with
``{glue:text}`findings.md::finding-<key>:s```, so they cannot drift apart. These tests check that
the landing page lists every finding, in order, and that no page pastes a finding that does not
exist (the build would also warn; this says which).
"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import jupytext

BOOK = Path(__file__).resolve().parents[1] / "book"
PASTE = re.compile(r"\{glue:text\}`findings\.md::finding-([\w-]+):s`")


def _findings():
    nb = jupytext.read(BOOK / "findings.md")
    for cell in nb.cells:
        if cell.cell_type != "code" or "FINDINGS = {" not in cell.source:
            continue
        for node in ast.parse(cell.source).body:
            if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "FINDINGS" for t in node.targets):
                return ast.literal_eval(node.value)
    raise AssertionError("findings.md defines no FINDINGS")


def test_findings_are_plain_sentences():
    findings = _findings()
    assert 5 <= len(findings) <= 8
    for key, sentence in findings.items():
        assert sentence.endswith(".") and sentence[0].isupper(), key
        assert not re.search(r"\d\.\d", sentence), f"{key}: a computed number belongs in a glued value"


def test_the_landing_page_lists_every_finding_in_order():
    assert PASTE.findall((BOOK / "intro.md").read_text()) == list(_findings())


def test_every_pasted_finding_exists():
    keys = set(_findings())
    pasted = {p.name: PASTE.findall(p.read_text()) for p in BOOK.glob("*.md")}
    assert pasted["conclusions.md"], "the conclusions paste no finding"
    unknown = {name: sorted(set(ks) - keys) for name, ks in pasted.items() if set(ks) - keys}
    assert not unknown, unknown
