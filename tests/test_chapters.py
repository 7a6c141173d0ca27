"""The chapters as single text sources (book/_ext/chapters.py) and the nbval collector that reads them.

Each chapter is one MyST Markdown notebook. The tests check that every chapter of the table of
contents is one, that jupytext and myst-nb read the same code from it (so nbval runs what the book
runs), that the checked outputs are stored where nbval reads them, that nbval fails on a changed
result, and that the build's execution cache is keyed on the package sources.
"""
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import jupytext
import pytest
import yaml
from myst_nb.core.read import read_myst_markdown_notebook

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
sys.path.insert(0, str(BOOK / "_ext"))
import chapters  # noqa: E402
import execution_cache  # noqa: E402

CHAPTERS = sorted(p for p in BOOK.glob("*.md") if chapters.is_chapter(p))


def _toc_files():
    def files(node):
        if isinstance(node, dict):
            yield from ([node["file"]] if "file" in node else [])
            for v in node.values():
                yield from files(v)
        elif isinstance(node, list):
            for v in node:
                yield from files(v)
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    return [toc["root"], *files(toc["parts"])]


def test_every_page_is_one_text_file_and_the_code_pages_are_chapters():
    assert not list(BOOK.glob("*.ipynb")), "chapters are MyST Markdown (book/<chapter>.md), not .ipynb"
    pages = [ROOT / f"{name}.md" for name in _toc_files()]
    assert all(p.is_file() for p in pages), [p.name for p in pages if not p.is_file()]
    code = [p for p in pages if "```{code-cell}" in p.read_text(encoding="utf-8")]
    assert len(code) >= 10 and all(chapters.is_chapter(p) for p in code)
    assert set(CHAPTERS) == set(code)


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_chapter_stores_its_checked_outputs_where_nbval_reads_them(path):
    nb = chapters.notebook(path)
    checked = [c for c in nb.cells if chapters.is_checked(c)]
    assert checked, f"{path.name} has no # NBVAL_CHECK_OUTPUT cell"
    for cell in checked:
        assert cell.execution_count == 1 and [o.output_type for o in cell.outputs] == ["stream"]
        assert cell.outputs[0].text == cell.metadata[chapters.KEY] and cell.outputs[0].text.strip()
    others = [c for c in nb.cells if c.cell_type == "code" and not chapters.is_checked(c)]
    assert all(not c.outputs and c.execution_count is None for c in others)
    assert not any(chapters.KEY in c.metadata for c in others), "a stored output on an unchecked cell"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_jupytext_and_myst_nb_read_the_same_code(path):
    """nbval (jupytext) executes exactly the cells the book (myst-nb) executes and renders."""
    text = path.read_text(encoding="utf-8")
    ours = [(c.cell_type, c.source) for c in jupytext.read(path, fmt=chapters.FORMAT).cells
            if c.cell_type == "code"]
    book = [(c.cell_type, c.source) for c in read_myst_markdown_notebook(text, path=str(path)).cells
            if c.cell_type == "code"]
    assert ours == book


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_a_chapter_survives_being_rewritten(path):
    """store_checked_outputs rewrites a chapter through jupytext: nothing but stored text may change."""
    text = path.read_text(encoding="utf-8")
    assert jupytext.writes(jupytext.reads(text, fmt=chapters.FORMAT), fmt=chapters.FORMAT) == text


def _chapter(tmp_path, body, stored=None):
    meta = "" if stored is None else "---\n" + yaml.safe_dump({chapters.KEY: stored}) + "---\n"
    text = textwrap.dedent("""\
        ---
        jupytext:
          text_representation:
            extension: .md
            format_name: myst
            format_version: 0.13
            jupytext_version: JUPYTEXT
        kernelspec:
          display_name: Python 3
          language: python
          name: python3
        ---

        # A chapter

        ```{code-cell} ipython3
        x = 6 * 7
        ```

        ```{code-cell} ipython3
        """).replace("JUPYTEXT", jupytext.__version__) + meta + "# NBVAL_CHECK_OUTPUT\n" + body + "\n```\n"
    path = tmp_path / "chapter.md"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_checked_cell_without_stored_text_is_refused(tmp_path):
    with pytest.raises(ValueError, match="stores no 'checked-output'"):
        chapters.notebook(_chapter(tmp_path, "print(x)"))


def test_plain_pages_are_not_chapters(tmp_path):
    assert not chapters.is_chapter(BOOK / "intro.md") and chapters.is_chapter(CHAPTERS[0])
    (tmp_path / "n.ipynb").write_text("{}")
    assert not chapters.is_chapter(tmp_path / "n.ipynb")


def _nbval(path):
    """``pytest --nbval-lax`` on one chapter outside book/, with the book's collector as a plugin."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(BOOK / "_ext"), str(ROOT / "src")]))
    return subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax", "-q", "-p", "no:cacheprovider",
                           "-p", "nbval_chapters", str(path)],
                          capture_output=True, text=True, timeout=180, cwd=path.parent, env=env)


@pytest.mark.slow
def test_nbval_passes_the_stored_text_and_fails_a_changed_one(tmp_path):
    good = _nbval(_chapter(tmp_path, "print(f'x = {x}')", stored="x = 42\n"))
    assert good.returncode == 0 and "2 passed" in good.stdout, good.stdout + good.stderr
    bad = _nbval(_chapter(tmp_path, "print(f'x = {x}')", stored="x = 43\n"))
    assert bad.returncode == 1 and "1 failed, 1 passed" in bad.stdout, bad.stdout + bad.stderr


@pytest.mark.slow
def test_store_writes_the_printed_text_into_the_chapter(tmp_path):
    path = _chapter(tmp_path, "print(f'x = {x}')\nprint('second line')", stored="old\n")
    before = path.read_text()
    assert chapters.store(path) == 1
    after = path.read_text()
    assert chapters.notebook(path).cells[2].outputs[0].text == "x = 42\nsecond line\n"
    assert "checked-output: |\n  x = 42\n  second line\n" in after
    # nothing else of the chapter changed
    def without_store(text):
        return re.sub(r"\n---\nchecked-output:.*?\n---\n", "\n", text, flags=re.S)
    assert without_store(before) == without_store(after) and before != after


def test_the_execution_cache_key_follows_the_package_sources(tmp_path, monkeypatch):
    src = tmp_path / "src" / "stsbook"
    src.mkdir(parents=True)
    (src / "a.py").write_text("x = 1\n")
    (tmp_path / "requirements.txt").write_text("numpy==2\n")
    monkeypatch.setattr(execution_cache, "ROOT", tmp_path)
    key = execution_cache.execution_key()
    assert execution_cache.execution_key() == key
    (src / "a.py").write_text("x = 2\n")
    changed = execution_cache.execution_key()
    (src / "a.py").write_text("x = 1\n")
    assert changed != key and execution_cache.execution_key() == key
    (tmp_path / "requirements.txt").write_text("numpy==3\n")
    assert execution_cache.execution_key() != key
    (tmp_path / "requirements.txt").write_text("numpy==2\n")
    monkeypatch.delenv("STSBOOK_PHONE_LAYOUTS")
    assert execution_cache.execution_key() != key  # the phone renderings are part of the outputs


def test_the_cache_folder_is_the_current_keys_and_older_ones_go(tmp_path):
    old = tmp_path / ".jupyter_cache" / "0123456789abcdef"
    old.mkdir(parents=True)
    path = execution_cache.cache_path(tmp_path / "html")
    assert path.parent == tmp_path / ".jupyter_cache" and path.name == execution_cache.execution_key()[:16]
    assert not old.exists()


def test_a_page_that_pastes_from_a_changed_page_is_outdated():
    sources = {"book/intro": "1. {glue:text}`findings.md::finding-eq19`",
               "book/conclusions": "x {glue:text}`findings.md::finding-drag` {glue:text}`c1-verdict`",
               "book/findings": "{glue:text}`finding-eq19`", "book/notation": "no paste"}
    assert execution_cache.pasting_docs(sources, {"book/findings"}) == {"book/intro", "book/conclusions"}
    assert execution_cache.pasting_docs(sources, {"book/notation"}) == set()
    assert execution_cache.pasting_docs(sources, {"book/findings", "book/intro"}) == {"book/conclusions"}
