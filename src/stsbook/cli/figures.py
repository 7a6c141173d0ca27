"""``stsbook figures``: regenerate every figure of the book as PNG and SVG.

``--layout stacked`` writes each figure's phone layout (its panels stacked, as the book serves
it to phones) to ``DIR/<name>-stacked.png`` and ``.svg``. A figure named with ``--only`` that
has no phone layout is an error (exit 2, before anything is drawn); when every figure is
written, those without one are skipped with one note line.
"""
from __future__ import annotations

import sys

from stsbook.cli.arguments import UsageError
from stsbook.cli.output import emit_json, note, progress_bar
from stsbook.cli.paths import output_dir

FORMATS = ("png", "svg")


def register(sub):
    """Add the ``stsbook figures`` subcommand (every registered figure of the book as PNG and SVG) and its options to the parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``stsbook`` parser; :func:`stsbook.cli.build_parser` passes it to
        the ``register`` of every module of :mod:`stsbook.cli`.
    """
    p = sub.add_parser("figures", help="regenerate every figure of the book (PNG and SVG)",
                       description="Render each registered book figure to DIR/<name>.png and .svg, "
                                   "printing each path as it is written.")
    p.add_argument("--out", metavar="DIR", type=output_dir(),
                   help="output directory (created if missing, but its parent must exist; "
                        "required unless --list)")
    p.add_argument("--only", nargs="*", metavar="NAME", help="render only these figures")
    p.add_argument("--layout", default="wide", choices=["wide", "stacked"],
                   help="'wide': the book's figures, DIR/<name>.png (default); 'stacked': their phone "
                        "layouts, panels stacked, DIR/<name>-stacked.png (a figure named with --only "
                        "that has none is an error; without --only such figures are skipped with a note)")
    p.add_argument("--list", action="store_true", help="list the figure names and exit")
    p.add_argument("--json", action="store_true", help="print the written files as JSON (at the end)")
    p.add_argument("--no-progress", action="store_true", help="never show the progress bar")
    p.set_defaults(func=_run)


def _run(args):
    from stsbook.figures import iter_save, load_all, selected

    if args.list:
        for name in load_all():
            print(name)
        return 0
    if not args.out:
        raise UsageError("--out DIR is required (unless --list)")
    reg = selected(args.only)                          # unknown names fail before any drawing
    names = list(reg)
    if args.layout == "stacked":
        flat = [name for name, fn in reg.items() if fn.phone_order is None]
        if flat and args.only:
            which = f"figure {flat[0]} has" if len(flat) == 1 else f"figures {', '.join(flat)} have"
            raise UsageError(f"--layout stacked: {which} no phone layout (use --layout wide)")
        if flat:
            note(f"--layout stacked: skipped {', '.join(flat)} (no phone layout)")
            names = [name for name in names if name not in flat]
    paths = []
    with progress_bar(len(names) * len(FORMATS), "figures", unit="file", disable=args.no_progress) as bar:
        written = iter_save(args.out, names=names, formats=FORMATS, layout=args.layout) if names else ()
        for path in written:
            paths.append(path)
            if bar is not None:
                bar.update(1)
            if not args.json:
                (bar.write if bar is not None else print)(str(path))
                sys.stdout.flush()
    if args.json:
        emit_json({"files": [str(p) for p in paths]})
    return 0
