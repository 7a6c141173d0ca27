"""The book's chapters as text: MyST Markdown notebooks, one file each, read and written by jupytext.

A chapter (``book/<name>.md`` with a ``jupytext``/``kernelspec`` header) is the single source of
its text and code; jupyter-book (myst-nb) executes and renders it, nbval executes and checks it
(``book/conftest.py``), and Jupyter opens it as a notebook through jupytext.

The only outputs a chapter keeps are those nbval compares: a code cell whose source starts with
``# NBVAL_CHECK_OUTPUT`` stores its printed text in its own metadata, under :data:`KEY`::

    ```{code-cell} ipython3
    ---
    tags: [hide-input]
    checked-output: |
      trace -2.00021, e-folding 17.1668 orbits
    ---
    # NBVAL_CHECK_OUTPUT
    print(...)
    ```

:func:`notebook` turns that back into the cell's stored output for nbval, and :func:`store`
(``book/_ext/store_checked_outputs.py``) executes a chapter and writes the new text there.
"""
from __future__ import annotations

from pathlib import Path

import jupytext
import nbformat
from jupytext.myst import CompactDumper

#: first line of a code cell whose printed output nbval compares with the stored one
MARK = "# NBVAL_CHECK_OUTPUT"
#: cell-metadata key of a checked cell's stored output (its stdout, as one string)
KEY = "checked-output"
#: jupytext's format of the chapters
FORMAT = "md:myst"


def _block_strings(dumper, text):
    """Multi-line strings as YAML literal blocks (``|``): one stored line per printed line."""
    style = "|" if "\n" in text and not any(line != line.rstrip() for line in text.split("\n")) else None
    return dumper.represent_scalar("tag:yaml.org,2002:str", text, style=style)


CompactDumper.add_representer(str, _block_strings)


def is_chapter(path):
    """Whether ``path`` is a chapter: a Markdown file whose front matter names a kernel.

    Parameters
    ----------
    path : path-like
        A file of ``book/``.

    Returns
    -------
    bool
        True for a MyST Markdown notebook (plain pages such as ``intro.md`` have no kernel).
    """
    path = Path(path)
    if path.suffix != ".md":
        return False
    head = path.read_text(encoding="utf-8")[:2000]
    return head.startswith("---\n") and "\nkernelspec:" in head.split("\n---", 1)[0]


def is_checked(cell):
    """Whether a notebook cell is a code cell that nbval checks (``# NBVAL_CHECK_OUTPUT``)."""
    return cell.cell_type == "code" and cell.source.lstrip().startswith(MARK)


def notebook(path):
    """A chapter as nbval reads it: its cells, and the stored output of each checked cell.

    Parameters
    ----------
    path : path-like
        The chapter (``book/<name>.md``).

    Returns
    -------
    nbformat.NotebookNode
        Version-4 notebook. A checked cell has its stored text as one ``stdout`` stream output
        (and an execution count, without which nbval ignores stored outputs); every other cell
        has none.

    Raises
    ------
    ValueError
        A checked cell has no stored output (nbval would then compare nothing).
    """
    path = Path(path)
    nb = jupytext.read(path, fmt=FORMAT)
    for i, cell in enumerate(c for c in nb.cells if c.cell_type == "code"):
        if is_checked(cell):
            if KEY not in cell.metadata:
                raise ValueError(f"{path.name}: code cell {i} is marked {MARK} but stores no '{KEY}'; "
                                 f"run book/_ext/store_checked_outputs.py {path}")
            cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text=cell.metadata[KEY])]
            cell.execution_count = 1
        else:
            cell.outputs, cell.execution_count = [], None
    return nb


def write(nb, path):
    """Write ``nb`` as the MyST Markdown chapter ``path`` (no outputs: only :data:`KEY` texts)."""
    jupytext.write(nb, Path(path), fmt=FORMAT)


def store(path, timeout=600):
    """Execute a chapter and store the output of each checked cell in the chapter itself.

    Parameters
    ----------
    path : path-like
        The chapter (``book/<name>.md``), executed in its own directory.
    timeout : float
        Seconds a cell may take.

    Returns
    -------
    int
        The number of checked cells stored.

    Raises
    ------
    ValueError
        A checked cell printed to stderr or displayed something other than text on stdout
        (only printed text is stored and compared).
    """
    from nbclient import NotebookClient

    path = Path(path)
    source = jupytext.read(path, fmt=FORMAT)
    run = jupytext.read(path, fmt=FORMAT)
    NotebookClient(run, timeout=timeout, kernel_name="python3",
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    stored = 0
    for i, (cell, done) in enumerate(zip(source.cells, run.cells)):
        if not is_checked(cell):
            cell.metadata.pop(KEY, None)
            continue
        kinds = {(o.output_type, o.get("name")) for o in done.outputs}
        if kinds - {("stream", "stdout")}:
            raise ValueError(f"{path.name}: checked cell {i} has outputs {sorted(kinds)}; only printed text is stored")
        cell.metadata[KEY] = "".join(o.text for o in done.outputs)
        stored += 1
    write(source, path)
    return stored
