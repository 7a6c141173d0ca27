"""Every registered figure keeps its text where it is drawn.

A label placed in data coordinates outside the axes limits either vanishes or, when the
book saves the figure with ``bbox_inches="tight"``, drags the saved image out to reach it
and leaves a blank band (issue 15: the Ince-Strutt chart's stray "Omega = 1.33", the
half-empty in-plane critical-amplitude figure). This test lays out each registered figure
with its defaults (built once per process, tests/figure_cache.py) and checks, from the renderer's own
text extents, that
* no text lies outside the figure, and
* no text placed in data coordinates lies outside its axes.
"""
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import figure_cache  # noqa: E402
import pytest  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402

SLACK = 1.0  # pixels: antialiasing of a text box that touches an edge


def _outside(inner, outer):
    return (inner.x0 < outer.x0 - SLACK or inner.y0 < outer.y0 - SLACK
            or inner.x1 > outer.x1 + SLACK or inner.y1 > outer.y1 + SLACK)


def misplaced_text(fig):
    """[(where, text)] of the texts of ``fig`` drawn outside the figure or outside their axes."""
    if not hasattr(fig.canvas, "get_renderer"):
        FigureCanvasAgg(fig)
    fig.draw_without_rendering()  # the layout and the text extents, without rasterising
    renderer = fig.canvas.get_renderer()
    texts = list(fig.texts)
    for ax in fig.axes:
        texts += list(ax.texts) + [ax.title, ax._left_title, ax._right_title,
                                   ax.xaxis.label, ax.yaxis.label]
        if ax.get_legend() is not None:
            texts += list(ax.get_legend().get_texts())
    bad = []
    for text in texts:  # tick labels are placed by matplotlib itself, and not drawn off-limits
        if not text.get_visible() or not text.get_text().strip():
            continue
        box = text.get_window_extent(renderer)
        if _outside(box, fig.bbox):
            bad.append(("outside the figure", text.get_text()))
            continue
        ax = text.axes
        if ax is not None and text in ax.texts and text.get_transform().contains_branch(ax.transData):
            if _outside(box, ax.get_window_extent(renderer)):
                bad.append(("outside its axes", text.get_text()))
    return bad


def test_the_check_catches_a_label_beyond_the_axes_limits():
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    ax.set_ylim(0, 1)
    ax.text(0.1, 1.05, "stray")  # inside the figure, above the axes
    ax.text(0.5, 0.5, "fine")
    assert misplaced_text(fig) == [("outside its axes", "stray")]
    plt.close(fig)


@pytest.mark.slow
@pytest.mark.parametrize("name", figure_cache.params())
def test_registered_figure_keeps_its_text_inside(name):
    bad = misplaced_text(figure_cache.wide(name))
    assert not bad, f"{name}: " + "; ".join(f"{t!r} {where}" for where, t in bad)
