"""One place for how the book's figures are sized for the web.

The book shows a figure as IPython's inline backend hands it over: a PNG at the figure's
dpi with ``bbox_inches="tight"`` (0.1 in padding on each side), at its natural width, shrunk
to the 688-px content column when wider. A 10-inch figure at 100 dpi is shrunk to 68 %, and
its 10-pt tick labels to 9 px. :func:`fit_to_column` therefore

* caps the figure's width so that the saved image is at most one column wide (shown 1:1),
  shrinking its height less than its width so multi-panel figures keep room for their
  panels, and
* raises every text below :data:`MIN_POINTS` to it, so every text is >= 11 px on screen,
* breaks an axes' title or axis label that has grown longer than its axes onto more lines
  (never inside a ``$...$`` math group).

The :func:`stsbook.figures.figure` registry applies it to every registered figure, so the
book, the CLI and the tests see the same figure.

On a phone the column is :data:`PHONE_COLUMN_PX` wide (a 390-px screen), and a figure made
for 688 px would be shown at half size (11-px text at 5.6 px). A registered figure that opts
in (``@figure(name, phone="rows")``) gets a phone rendering: :func:`stack_panels` moves its
panels, with their colorbars, legends and twin axes, into one column, in reading order by rows
or by columns of the wide grid, and :func:`fit_to_column` fits it to the phone column; the data
drawn are the wide figure's own (:mod:`stsbook.figures.web` serves both).

Every figure module starts its figures with :func:`new_figure` (no pyplot, constrained layout).
"""
from __future__ import annotations

import re
import warnings

import numpy as np
from matplotlib.collections import PathCollection
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.text import Text
from matplotlib.transforms import Bbox, BboxBase, IdentityTransform, blended_transform_factory
from matplotlib.ticker import MaxNLocator, NullFormatter

#: a word of a label, for line breaking: a run of non-spaces, with a $...$ group kept whole; a
#: no-break space (U+00A0) joins, as in "Eq.\u00a019"
_WORD = re.compile(r"[^ \t\n$]*\$[^$]*\$[^ \t\n]*|[^ \t\n]+")

#: CSS width of the Jupyter Book content column at a 1280-px window
COLUMN_PX = 688
#: ``bbox_inches="tight"`` pads the saved image by this much on each side
PAD_INCHES = 0.1
#: smallest on-screen text height the book accepts
MIN_PX = 11.0
#: smallest font size, in points, at 100 dpi shown 1:1 (11 px = 7.9 pt; a little margin)
MIN_POINTS = 8.3
#: CSS width of a figure in the content column of a 390-px phone (the theme's 16-px page
#: padding, then the output area's margins)
PHONE_COLUMN_PX = 342
#: panel orders of :func:`stack_panels`: the wide grid read row by row, or column by column
STACK_ORDERS = ("rows", "columns")


def max_width_inches(dpi, column_px=COLUMN_PX):
    """Widest figure, in inches, whose tight PNG at ``dpi`` fits a ``column_px`` column 1:1.

    Parameters
    ----------
    dpi : float
        Figure resolution (dots per inch).
    column_px : float
        Column width in CSS pixels (default the book's :data:`COLUMN_PX`).

    Returns
    -------
    float
        ``column_px / dpi`` less the tight-bbox padding on both sides (and 0.02 in of margin).
    """
    return column_px / dpi - 2 * PAD_INCHES - 0.02


def new_figure(figsize, **kw):
    """An empty figure as every figure module starts one: built without pyplot, constrained layout.

    Without pyplot the figure is not tracked by a figure manager, so explorers can build hundreds
    of them without leaking memory; constrained layout lays out its grid of panels.

    Parameters
    ----------
    figsize : tuple of float
        Width and height in inches (before :func:`fit_to_column`).
    **kw
        Further keywords of :class:`matplotlib.figure.Figure` (e.g. ``dpi``).

    Returns
    -------
    matplotlib.figure.Figure
        ``Figure(figsize=figsize, layout="constrained", **kw)``.
    """
    return Figure(figsize=figsize, layout="constrained", **kw)


def fit_to_column(fig, column_px=COLUMN_PX):
    """Cap ``fig``'s width to a ``column_px`` column and raise its small texts; return ``fig``.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        Changed in place: size, font sizes below :data:`MIN_POINTS` (scaled to its dpi), and
        titles or axis labels longer than their axes broken onto lines.
    column_px : float
        Column width in CSS pixels (default the book's :data:`COLUMN_PX`).

    Returns
    -------
    matplotlib.figure.Figure
        The same ``fig``.
    """
    width, height = fig.get_size_inches()
    cap = max_width_inches(fig.dpi, column_px)
    if width > cap:
        shrink = cap / width
        fig.set_size_inches(cap, height * shrink ** 0.25)
    min_points = MIN_POINTS * 100.0 / fig.dpi
    for text in fig.findobj(Text):
        if text.get_fontsize() < min_points:
            text.set_fontsize(min_points)
    for ax in fig.axes:  # tick labels made at draw time follow the axis' settings
        for which, labels in (("x", ax.get_xticklabels()), ("y", ax.get_yticklabels())):
            if any(t.get_fontsize() < min_points for t in labels):
                ax.tick_params(axis=which, labelsize=min_points)
    _fit_legends_below(fig)
    _wrap_long_labels(fig)
    fig._stsbook_fitted_to = column_px  # what fitted_to reads
    return fig


def fitted_to(fig):
    """The column width (CSS px) that :func:`fit_to_column` last fitted ``fig`` to, or None.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        Any figure.

    Returns
    -------
    float or None
        ``column_px`` of the last :func:`fit_to_column` call on ``fig``; None if never fitted
        (a figure changed after fitting keeps the mark: fit it again yourself).
    """
    return getattr(fig, "_stsbook_fitted_to", None)


def _fill(text, fraction):
    """``text`` broken into lines of about ``fraction`` of its length (math groups kept whole)."""
    words = _WORD.findall(text)
    limit = max(1, int(len(text) * fraction))
    lines, line = [], ""
    for word in words:
        if line and len(line) + 1 + len(word) > limit:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}" if line else word
    return "\n".join(lines + [line])


def _wrap_long_labels(fig):
    """Break titles and axis labels wider (x) or taller (y) than their axes onto more lines,
    and a figure title wider than the figure; a second pass catches a title that a broken y
    label (wider now, so its axes narrower) left too wide."""
    for _ in range(2):
        if not _wrap_pass(fig):
            break


def _wrap_pass(fig):
    """One pass of :func:`_wrap_long_labels` over the drawn figure; True when it broke a text."""
    fig.draw_without_rendering()
    broke = False
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        box = ax.get_window_extent()
        for text, along in ((ax.title, "width"), (ax._left_title, "width"),
                            (ax._right_title, "width"), (ax.xaxis.label, "width"),
                            (ax.yaxis.label, "height")):
            label = text.get_text()
            if not label.strip() or not text.get_visible():
                continue
            size = getattr(text.get_window_extent(), along)
            room = getattr(box, along)
            if size > room:
                _wrap(text, 0.95 * room / size)
                broke = True
    title = fig._suptitle  # broken again while a line is too wide
    for _ in range(3):  # (math source is longer than it is drawn: a line may still be too wide)
        if title is None or not title.get_visible() or not title.get_text().strip():
            break
        size, room = title.get_window_extent().width, fig.bbox.width
        if size <= room:
            break
        _wrap(title, 0.95 * room / size)
        broke = True
    return broke


def _wrap(text, fraction):
    """Break a Text onto lines of ``fraction`` of its length, keeping the text it had first.

    A text already on several lines (its own line breaks, or an earlier pass's) has its longest
    line as its length: each line longer than ``fraction`` of it is broken in turn, the others
    are kept.
    """
    original = text.get_text()
    if not hasattr(text, "_stsbook_one_line"):
        text._stsbook_one_line = original
    if "\n" not in original:
        text.set_text(_fill(original, fraction))
        return
    lines = original.split("\n")
    limit = max(1, int(max(len(line) for line in lines) * fraction))
    text.set_text("\n".join(_fill(line, limit / len(line)) if len(line) > limit else line
                            for line in lines))


def _unwrap(fig):
    """Put back on one line every text that :func:`_wrap_long_labels` broke."""
    for text in fig.findobj(Text):
        line = getattr(text, "_stsbook_one_line", None)
        if line is not None:
            text.set_text(line)
            del text._stsbook_one_line


def _panels(fig):
    """The figure's panels: (row, column) of the wide grid -> the axes drawn there (twins too)."""
    panels, grids = {}, set()
    for ax in fig.axes:
        spec = ax.get_subplotspec()
        if spec is None:
            if ax.get_label() == "<colorbar>":
                continue  # constrained layout places a colorbar beside its parent axes
            raise ValueError("stack_panels: an axes placed by hand (add_axes) cannot be stacked")
        grids.add(id(spec.get_gridspec()))
        if len(grids) > 1:
            raise ValueError("stack_panels: panels of several grids cannot be stacked")
        key = (spec.rowspan.start, spec.colspan.start)
        panels.setdefault(key, []).append(ax)
    return panels


def stack_panels(fig, order="rows", columns=1, panel_height=None, column_px=PHONE_COLUMN_PX):
    """Move ``fig``'s panels into one column (or a few) for a phone; return ``fig``.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure whose panels come from one grid (``fig.subplots``, ``add_subplot``), laid out
        by constrained layout. Colorbars, legends, twin and secondary axes follow their panel.
    order : {"rows", "columns"}
        Reading order of the wide grid: row by row, or column by column (for a grid whose
        columns are cases and whose rows are views of one case).
    columns : int
        Columns of the phone grid, filled row by row in that order (2 for a grid of many
        small charts).
    panel_height : float, optional
        Height of each panel in inches, labels included; by default the wide panel's aspect
        at the phone panel's width, between 1.6 in and 0.8 of the phone figure's width.
    column_px : int
        CSS width of the phone's figure column; the figure is made as wide as it shows 1:1
        at 100 dpi.

    Returns
    -------
    matplotlib.figure.Figure
        ``fig`` itself, resized to ``max_width_inches(fig.dpi, column_px)`` and
        ``panel_height`` per row, its small texts raised by :func:`fit_to_column` and the
        labels that were broken for narrow wide panels put back on one line (then broken
        again where the phone panel is too narrow). Tick labels that a shared axis hid are
        shown again unless the panel below (x) or to the left (y) shares that axis, and an
        axis label is copied to a panel that shows its ticks without a label. In one column, a
        legend that crowds its panel (outside it, or over a third of it) moves to a row of its
        own below the panel, one entry a line; a figure legend wider than the figure gets
        fewer columns.

    Raises
    ------
    ValueError
        For an unknown ``order``, a ``columns`` below 1, or axes that are not panels of one grid.
    """
    if order not in STACK_ORDERS:
        raise ValueError(f"order must be one of {', '.join(STACK_ORDERS)} (got {order!r})")
    if int(columns) < 1:
        raise ValueError(f"columns must be >= 1 (got {columns!r})")
    columns = int(columns)
    panels = _panels(fig)
    keys = sorted(panels, key=(lambda k: k) if order == "rows" else (lambda k: (k[1], k[0])))
    wide = panels[keys[0]][0].get_subplotspec().get_gridspec()
    phone_width = max_width_inches(fig.dpi, column_px)
    if panel_height is None:
        width, height = fig.get_size_inches()
        aspect = (height / wide.nrows) / (width / wide.ncols)
        panel_height = min(max(aspect * phone_width / columns, 1.6), 0.8 * phone_width)
    _unwrap(fig)
    rows = -(-len(keys) // columns)
    cells = {(i // columns, i % columns): panels[k] for i, k in enumerate(keys)}
    _place(fig, cells, rows, columns, [panel_height] * rows)
    fig.set_size_inches(phone_width, panel_height * rows)
    legend_rows = None
    if columns == 1 and any(ax.get_legend() is not None for ax in fig.axes):
        cells, legend_rows = _legends_below(fig, cells, panel_height)
    for (r, c), axes in cells.items():
        for ax in axes:
            _show_own_ticks(ax, below=cells.get((r + 1, c), []), left=cells.get((r, c - 1), []))
            if columns > 1 and ax.get_xscale() == "linear":
                ax.xaxis.set_major_locator(MaxNLocator(nbins=2))  # panels half as wide: fewer ticks
    if fig.legends:
        _fit_figure_legends(fig)
    fit_to_column(fig, column_px)
    if columns == 1:
        _fit_rows(fig, *(legend_rows or ([panel_height] * rows, [])))
    _drop_crowded_minor_labels(fig)
    return fig


def _place(fig, cells, rows, columns, heights, extra=()):
    """Put each cell's axes at its (row, column) of a new grid with row ``heights`` (inches)."""
    grid = fig.add_gridspec(rows, columns, height_ratios=heights)
    for (r, c), axes in cells.items():
        for ax in axes:
            ax.set_subplotspec(grid[r, c])
    return grid


def _crowding(ax, legend):
    """True when ``legend`` sits outside its axes, covers more than a third of it, or lies over
    the data drawn in it (:func:`covers_data`)."""
    lb, ab = legend.get_window_extent(), ax.bbox
    outside = lb.x0 < ab.x0 - 2 or lb.x1 > ab.x1 + 2 or lb.y0 < ab.y0 - 2 or lb.y1 > ab.y1 + 2
    return outside or lb.width * lb.height > ab.width * ab.height / 3 or covers_data(ax, lb)


def covers_data(ax, box, slack=2.0):
    """True when the display box ``box`` (shrunk by ``slack`` px) lies over data drawn in ``ax``
    or in an axes over the same box (a twin): a line in data coordinates crossing it, a marker or
    scatter point inside it, or an image under it.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A drawn axes (positions as last drawn).
    box : matplotlib.transforms.Bbox
        Display coordinates, e.g. a legend's window extent.
    slack : float
        Pixels by which ``box`` may touch the data.

    Returns
    -------
    bool
    """
    inner = Bbox.from_extents(max(box.x0, ax.bbox.x0) + slack, max(box.y0, ax.bbox.y0) + slack,
                              min(box.x1, ax.bbox.x1) - slack, min(box.y1, ax.bbox.y1) - slack)
    if inner.width <= 0 or inner.height <= 0:
        return False
    for other in ax.figure.axes:
        if other is not ax and other.bbox.bounds != ax.bbox.bounds:
            continue
        for line in other.get_lines():
            transform = line.get_transform()
            if not line.get_visible() or not transform.contains_branch(other.transData):
                continue  # axhline, axvline: guides across the axes, as the grid
            path = transform.transform_path(line.get_path())
            if line.get_linestyle() in ("None", "none", "", " "):
                if inner.count_contains(path.vertices[np.isfinite(path.vertices).all(axis=1)]):
                    return True
            elif path.intersects_bbox(inner, filled=False):
                return True
        for coll in other.collections:
            if isinstance(coll, PathCollection) and coll.get_visible() and len(coll.get_offsets()):
                xy = coll.get_offset_transform().transform(np.asarray(coll.get_offsets(), float))
                if inner.count_contains(xy[np.isfinite(xy).all(axis=1)]):
                    return True
        if any(im.get_visible() and im.get_window_extent().overlaps(inner) for im in other.images):
            return True
    return False


class _BelowXAxis(BboxBase):
    """A flat box (display coordinates) under the x axis of ``ax``, its tick labels and label
    included, ``pad`` points below them: a legend anchored to it by its top sits under the
    axes however the layout moves them or the labels grow."""

    def __init__(self, ax, pad=4.0):
        super().__init__()
        self._ax, self._pad = ax, pad
        self.set_children(ax.bbox)  # moved axes: the legend's anchor is recomputed

    def get_points(self):
        ax = self._ax
        box = ax.bbox
        under = ax.xaxis.get_tightbbox(ax.figure._get_renderer())
        bottom = box.y0 if under is None else min(box.y0, under.y0)
        y = bottom - self._pad * ax.figure.dpi / 72.0
        self._invalid = 0  # so that the next move of the axes invalidates the anchor again
        return np.array([[box.x0, y], [box.x1, y]])


def legend_below(ax, *args, pad=4.0, **kwargs):
    """A legend of ``ax`` centred under its x axis (ticks and label), off the data.

    Constrained layout leaves room for it; on a phone :func:`stack_panels` moves it to a row
    of its own below the panel.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    *args
        Handles and labels, as for :meth:`matplotlib.axes.Axes.legend`.
    pad : float
        Points between the x axis label and the legend's top.
    **kwargs
        Further keywords of :meth:`matplotlib.axes.Axes.legend` (``ncols``, ``fontsize``, ...);
        ``loc`` and the anchor are set here.

    Returns
    -------
    matplotlib.legend.Legend
    """
    legend = ax.legend(*args, loc="upper center", bbox_to_anchor=_BelowXAxis(ax, pad),
                       bbox_transform=IdentityTransform(), **kwargs)
    legend._stsbook_below = (pad, kwargs)  # what _fit_legends_below needs to redo it
    return legend


def _fit_legends_below(fig):
    """Give a legend of :func:`legend_below` wider than its panel's share of the figure fewer
    columns (constrained layout would narrow the panel to the legend's width, or collapse)."""
    renderer = fig._get_renderer()
    for ax in fig.axes:
        old = ax.get_legend()
        made = getattr(old, "_stsbook_below", None)
        if made is None or ax.get_subplotspec() is None:
            continue
        pad, kwargs = made
        spec = ax.get_subplotspec()
        room = 0.9 * fig.bbox.width * len(spec.colspan) / spec.get_gridspec().ncols
        labels = [t.get_text() for t in old.texts]
        ncols = old._ncols
        while ncols > 1 and old.get_window_extent(renderer).width > room:
            ncols -= 1
            handles, title = old.legend_handles, old.get_title()
            sizes = {"fontsize": old.texts[0].get_fontsize()}  # as raised by fit_to_column
            if title.get_text():
                sizes["title_fontsize"] = title.get_fontsize()
            old.remove()
            old = legend_below(ax, handles, labels, pad=pad, **{**kwargs, **sizes, "ncols": ncols})


def _legends_below(fig, cells, panel_height):
    """Move a legend that crowds its one-column panel into a row of its own right below it;
    return the panels' new cells (the legend rows hold no panel) and the legend rows
    ``(heights, [(row, holder axes)])`` for :func:`_fit_rows`, or None."""
    with warnings.catch_warnings():  # a legend too big for its panel is what is looked for
        warnings.filterwarnings("ignore", "constrained_layout not applied", UserWarning)
        fig.draw_without_rendering()
    # a label longer than the phone's width, less the legend's handle (about 0.6 em a
    # character, 3 em for the handle), goes on more lines
    chars = fig.get_figwidth() * 72 / 0.6
    heights, new_cells, legends = [], {}, []
    for r in sorted(k[0] for k in cells):
        new_cells[(len(heights), 0)] = cells[(r, 0)]
        heights.append(panel_height)
        for ax in cells[(r, 0)]:
            old = ax.get_legend()
            if old is None or not old.texts or not _crowding(ax, old):
                continue
            size = old.texts[0].get_fontsize()
            labels = [t.get_text() for t in old.texts]
            room = chars / size - 3 / 0.6
            labels = [_fill(t, room / len(t)) if len(t) > room else t for t in labels]
            lines = sum(1 + t.count("\n") for t in labels)
            legends.append((len(heights), old, labels, size))
            heights.append((lines * 1.25 * size + 4) / 72.0)  # sized to the legend at the end
    if not legends:
        return cells, None
    grid = _place(fig, new_cells, len(heights), 1, heights)
    holders = []
    for row, old, labels, size in legends:
        holder = fig.add_subplot(grid[row, 0])
        holder.axis("off")
        handles = old.legend_handles
        old.remove()
        # centred on the figure, not on the axes (which the panels' y labels push right), and
        # left out of constrained layout (:func:`_fit_rows` sizes its row to it): a
        # legend wider than its axes would otherwise narrow every panel of the column
        holder.legend(handles, labels, loc="center", ncols=1, frameon=False, fontsize=size,
                      bbox_to_anchor=(0.5, 0.5),
                      bbox_transform=blended_transform_factory(fig.transFigure, holder.transAxes))
        holder.get_legend().set_in_layout(False)
        holders.append((row, holder))
    fig.set_size_inches(fig.get_figwidth(), sum(heights))
    return new_cells, (heights, holders)


#: room left above and below a legend in its own row, inches
LEGEND_ROW_PAD = 0.04


def _fit_rows(fig, heights, holders):
    """Make each legend row of :func:`_legends_below` (``holders``: [(row, holder axes)]) as
    tall as its legend (no empty band around it) and each panel row of the one-column grid
    ``heights[row]`` tall, labels included, with its axes at least half as tall as the figure is
    wide (tall titles and labels do not squash it to a strip); the figure's height follows. A
    figure without legend rows whose panels are tall enough is left as it is."""
    rows = {row for row, _ in holders}
    panels = [ax for ax in fig.axes if ax.axison and ax.get_visible()
              and ax.get_subplotspec() is not None]
    if not panels:
        return
    ref = holders[0][1] if holders else panels[0]
    ref_row = ref.get_subplotspec().rowspan.start
    grid = ref.get_subplotspec().get_gridspec()
    engine = fig.get_layout_engine()
    h_pad = engine.get().get("h_pad", 0.0) if engine is not None else 0.0
    panel = max(heights[r] for r in range(len(heights)) if r not in rows)
    for _ in range(4):
        fig.draw_without_rendering()
        # constrained layout shares the height ratios out over what the margins leave: inches
        # of axes height per unit of ratio (``scale``), the same for every row
        scale = ref.bbox.height / fig.dpi / heights[ref_row]
        margins = fig.get_figheight() - scale * sum(heights)
        decorations = max((ax.get_tightbbox().height - ax.bbox.height) / fig.dpi for ax in panels)
        natural = panel - decorations - 2 * h_pad
        floor = 0.5 * fig.get_figwidth()
        if not holders and min(ax.bbox.height for ax in panels) / fig.dpi >= floor - 0.02:
            break
        target = max(natural, floor) / panel
        wanted = {row: h.get_legend().get_window_extent().height / fig.dpi + 2 * LEGEND_ROW_PAD
                  for row, h in holders}
        if abs(target - scale) * panel < 0.02 and all(
                abs(w - scale * heights[row]) < 0.02 for row, w in wanted.items()):
            break
        for row, w in wanted.items():
            heights[row] = w / target
        grid.set_height_ratios(heights)
        fig.set_size_inches(fig.get_figwidth(), margins + target * sum(heights))


def _drop_crowded_minor_labels(fig):
    """Hide the minor tick labels of a log axis (matplotlib labels 2, 3, 5 x 10^n when the axis
    spans few decades) whose tick labels overlap in the narrow phone panel."""
    if not any(axis.get_scale() == "log" and axis.get_visible() for ax in fig.axes
               if ax.axison and ax.get_visible() for axis in (ax.xaxis, ax.yaxis)):
        return  # nothing to look at: spare the layout pass
    fig.draw_without_rendering()
    for ax in fig.axes:
        if not ax.axison or not ax.get_visible():
            continue
        for axis, start in ((ax.xaxis, "x0"), (ax.yaxis, "y0")):
            if axis.get_scale() != "log" or not axis.get_visible():
                continue
            lo, hi = sorted(axis.get_view_interval())
            boxes = sorted((t.label1.get_window_extent() for t in
                            axis.get_major_ticks() + axis.get_minor_ticks()
                            if lo <= t.get_loc() <= hi and t.label1.get_visible()
                            and t.label1.get_text().strip()), key=lambda b: getattr(b, start))
            if any(a.overlaps(b) for a, b in zip(boxes, boxes[1:])):
                axis.set_minor_formatter(NullFormatter())


def _fit_figure_legends(fig):
    """Give a figure legend wider than the figure fewer columns (halved until it fits), at its
    own font size. Its size is measured without a layout pass, which a legend wider than the
    figure would make constrained layout give up on (with a warning)."""
    renderer = fig._get_renderer()
    for old in list(fig.legends):
        ncols = old._ncols
        while ncols > 1 and old.get_window_extent(renderer).width > fig.bbox.width:
            loc = next((name for name, code in Legend.codes.items() if code == old._loc), "best")
            if getattr(old, "_outside_loc", None):
                loc = f"outside {loc}"
            handles, labels = old.legend_handles, [t.get_text() for t in old.texts]
            size = old.texts[0].get_fontsize()
            ncols = max(1, ncols // 2)
            fig.legends.remove(old)
            old = fig.legend(handles, labels, ncols=ncols, loc=loc, fontsize=size)
    # the panels' rows were sized without the legends above or below them: make room for those
    extra = sum(lg.get_window_extent(renderer).height for lg in fig.legends
                if getattr(lg, "_outside_loc", None)) / fig.dpi
    fig.set_size_inches(fig.get_figwidth(), fig.get_figheight() + extra)


def _show_own_ticks(ax, below, left):
    """Tick and axis labels of a moved panel (``below``, ``left``: the axes of its neighbours)."""
    side = "right" if ax.yaxis.get_label_position() == "right" else "left"
    if side == "left" and any(ax.get_shared_y_axes().joined(ax, o) for o in left):
        ax.yaxis.set_tick_params(labelleft=False)  # the panel to the left shows the same y axis
        ax.set_ylabel("")
    else:
        ax.yaxis.set_tick_params(**{f"label{side}": True})
        if not ax.get_ylabel():
            ax.set_ylabel(next((o.get_ylabel() for o in ax.get_shared_y_axes().get_siblings(ax)
                                if o.get_ylabel()), ""))
    if any(ax.get_shared_x_axes().joined(ax, b) for b in below):
        return  # the panel below shows the same x axis
    ax.xaxis.set_tick_params(labelbottom=True)
    if not ax.get_xlabel():
        ax.set_xlabel(next((o.get_xlabel() for o in ax.get_shared_x_axes().get_siblings(ax)
                            if o.get_xlabel()), ""))
