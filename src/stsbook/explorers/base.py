r"""Shared pieces of the slider explorers: the ipywidgets import, PNG encoding and the
kernel-free frame explorer.

* :func:`frame_explorer` renders a figure at a handful of parameter values once, at build
  time, into PNG ``Image`` widgets held in a ``Stack``; a ``SelectionSlider`` is tied to the
  stack by :func:`ipywidgets.jslink` (a link that lives in the browser), so the built HTML book
  switches frames with no kernel at all. :func:`frame_grid_explorer` does the same for two
  sliders over a grid of two parameters (a Stack of Stacks). Both hold a wide and a phone frame
  set (:func:`render_frames`, :func:`frame_stack`), of which the static book shows one.
* :func:`widgets`, :func:`attach_agg` and :func:`fast_png` serve the live explorers' update
  loop: one persistent pyplot-free figure, redrawn in place and encoded with light compression.
* :func:`slider_options`, :func:`mass_ratio_slider`, :func:`amplitude_slider` and
  :func:`observe` set up the live explorers' controls: one slider style, the two sliders of the
  paper's parameters :math:`m_s/m_t` (logarithmic) and :math:`A_0/l_c`, and the change -> update
  wiring.
"""
from __future__ import annotations

import html

import numpy as np

__all__ = ["COLUMN_PX", "PHONE_MEDIA", "frame_explorer", "frame_grid_explorer", "render_frames", "frame_stack",
           "widgets", "attach_agg", "fast_png", "slider_options", "mass_ratio_slider", "amplitude_slider",
           "observe"]


def widgets():
    """The ``ipywidgets`` module, imported on first use (so that importing an explorer module costs nothing).

    Returns
    -------
    module
        ``ipywidgets``.
    """
    import ipywidgets

    return ipywidgets


def attach_agg(fig):
    """Give a pyplot-free figure a persistent Agg canvas, reused across the live redraws.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure built without pyplot.

    Returns
    -------
    matplotlib.figure.Figure
        The same figure, now with ``fig.canvas`` an Agg canvas.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    return fig


def fast_png(fig, dpi):
    """Draw ``fig`` once on its Agg canvas and encode it with light PNG compression (live redraws).

    ``savefig`` would draw the figure twice and compress harder; a live explorer redraws on every
    slider move, so one draw and ``compress_level=1`` are what it needs.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure with an Agg canvas (:func:`attach_agg`).
    dpi : float
        Resolution of the image.

    Returns
    -------
    bytes
        The PNG file.
    """
    import io

    from PIL import Image

    fig.set_dpi(dpi)
    fig.canvas.draw()
    buf = io.BytesIO()
    Image.fromarray(np.asarray(fig.canvas.buffer_rgba())).save(buf, format="png",
                                                                compress_level=1)
    return buf.getvalue()


def slider_options(description_width="7em", max_width="520px"):
    """Keyword arguments shared by the sliders of one live explorer.

    The sliders recompute on release (``continuous_update=False``: a live explorer's update
    takes a noticeable fraction of a second), carry their labels in a column of one width and
    shrink with a narrow screen.

    Parameters
    ----------
    description_width : str
        CSS width of the label column, e.g. ``"7em"``.
    max_width : str
        CSS width a slider takes at most, e.g. ``"520px"``.

    Returns
    -------
    dict
        ``continuous_update``, ``style`` and ``layout`` (one ``ipywidgets.Layout``, shared by
        every slider made with the dictionary), to pass as ``**options``.
    """
    w = widgets()
    return dict(continuous_update=False, style={"description_width": description_width},
                layout=w.Layout(width=f"min(100%, {max_width})"))


def mass_ratio_slider(value, options, *, min_exponent=-3, step=0.01):
    r"""Logarithmic slider of the mass ratio :math:`m_s/m_t`, from ``10**min_exponent`` to 10.

    Parameters
    ----------
    value : float
        Initial :math:`m_s/m_t` (dimensionless, > 0 on a logarithmic slider).
    options : dict
        :func:`slider_options` of the explorer.
    min_exponent : float
        Decimal exponent of the smallest mass ratio.
    step : float
        Step of the decimal exponent.

    Returns
    -------
    ipywidgets.FloatLogSlider
        Labelled ``ms/mt``, read out with three significant digits.
    """
    return widgets().FloatLogSlider(value=value, base=10, min=min_exponent, max=1, step=step,
                                    readout_format=".3g", description="ms/mt", **options)


def amplitude_slider(value, options, *, max_value=0.3, step=0.001, min_value=0.0):
    r"""Slider of the wave amplitude over the tether length, :math:`A_0/l_c` (dimensionless).

    Parameters
    ----------
    value : float
        Initial :math:`A_0/l_c`.
    options : dict
        :func:`slider_options` of the explorer.
    max_value : float
        Largest :math:`A_0/l_c`.
    step : float
        Slider step.
    min_value : float
        Smallest :math:`A_0/l_c`.

    Returns
    -------
    ipywidgets.FloatSlider
        Labelled ``A0/lc``, read out with three decimals.
    """
    return widgets().FloatSlider(value=value, min=min_value, max=max_value, step=step,
                                 readout_format=".3f", description="A0/lc", **options)


def observe(controls, update, *, errors=(), report=None):
    """Call ``update()`` whenever one of ``controls`` changes its value.

    Parameters
    ----------
    controls : iterable of ipywidgets widgets
        The explorer's sliders, toggles and boxes.
    update : callable
        Called with no argument after each change (the explorer's redraw).
    errors : tuple of exception classes
        Failures of ``update`` shown to the reader instead of raised (e.g. ``ValueError`` for
        parameters outside a model's range); other exceptions propagate.
    report : ipywidgets.HTML, optional
        Where such a failure is shown, as one red line (needed when ``errors`` is not empty).
    """
    def changed(change):
        try:
            update()
        except errors as exc:
            report.value = f'<span style="color:#b00">{html.escape(str(exc))}</span>'

    for control in controls:
        control.observe(changed, names="value")


#: Width in CSS pixels of the book's text column on a 1280-px screen (sphinx-book-theme).
COLUMN_PX = 688


#: CSS media query of a phone, under which the book shows the stacked frames (as its figures)
PHONE_MEDIA = "(max-width: 600px)"


def _phone_png(fig, order, columns):
    """PNG of ``fig`` restyled in place for a phone: panels stacked, two image pixels per CSS pixel.

    The stacked figure is drawn at its own size, not cropped to a tight box: constrained layout
    already fills it edge to edge, and the tight box would cost one more full draw a frame.
    """
    from stsbook.figures import phone_layout, web

    phone_layout(fig, order, columns)
    return web.png(fig, dpi=2 * fig.dpi, palette=True, tight=False)


def render_frames(render, values, *, dpi=72, phone="rows", phone_columns=1):
    """Draw ``render(value)`` for each value into a wide PNG and, unless ``phone`` is None, a phone PNG.

    Each figure is fitted to the book's text column (:func:`stsbook.figures.style.fit_to_column`:
    a frame is shown as wide as the column, so its text must read at that width, >= 11 px) and
    drawn once wide, at no fewer than two image pixels per CSS pixel of the column
    (``2 * COLUMN_PX`` across the figure's width), then restyled in place with its
    panels stacked (:func:`stsbook.figures.phone_layout`; same data, nothing recomputed) and drawn
    again at two image pixels per CSS pixel of a phone's column. Both PNGs carry the smallest-text
    record of :func:`stsbook.figures.web.png`, which the browser tests read.

    Parameters
    ----------
    render : callable
        ``render(value) -> matplotlib.figure.Figure``.
    values : sequence
        Parameter values, one frame each.
    dpi : int
        Lowest resolution of the wide frames.
    phone : {"rows", "columns"} or None
        Reading order of the figure's panels in its phone frames; None: no phone frames.
    phone_columns : int
        Columns of the phone grid.

    Returns
    -------
    frames : list of bytes
        The wide PNGs, one per value.
    phone_frames : list of bytes
        The phone PNGs, one per value (empty when ``phone`` is None).
    """
    from stsbook.figures import web
    from stsbook.figures.style import fit_to_column, fitted_to

    frames, phone_frames = [], []
    for v in values:
        fig = render(v)
        if fitted_to(fig) != COLUMN_PX:  # a frame fills the column: its text must read there
            fit_to_column(fig)  # (a registered figure comes fitted: one layout pass less)
        frames.append(web.png(fig, dpi=max(dpi, 2 * COLUMN_PX / fig.get_figwidth()), tight=False))
        if phone is not None:  # the same figure, restyled: the data are drawn once
            phone_frames.append(_phone_png(fig, phone, phone_columns))
        fig.clear()
    return frames, phone_frames


def frame_stack(pngs, kind, *, start=0, max_width="900px", first_index=0, **layout):
    """A ``Stack`` of PNG ``Image`` frames, one frame set of a kernel-free explorer.

    Parameters
    ----------
    pngs : sequence of bytes
        The frames.
    kind : {"wide", "phone"} or None
        The frame set: the stack gets the CSS class ``stsbook-<kind>-frames``, by which the
        static book shows the wide or the phone set (:data:`PHONE_MEDIA`); None for an inner
        stack of a nested explorer (its outer stack carries the set's class).
    start : int
        Index of the frame shown first.
    max_width : str
        CSS width the frames take at most.
    first_index : int
        Number of the first frame in the CSS classes ``stsbook-frame-<i>`` of the images (the
        frames of a grid explorer are numbered across its inner stacks).
    **layout
        CSS layout of the stack (e.g. ``display="none"`` for a phone set in Jupyter).

    Returns
    -------
    ipywidgets.Stack
        Its i-th child is the i-th frame, an ``Image`` of CSS class ``stsbook-frame-<first_index + i>``.
    """
    w = widgets()
    images = []
    for i, png in enumerate(pngs):
        img = w.Image(value=png, format="png",
                      layout=w.Layout(width="100%", max_width=max_width, height="auto"))
        img.add_class(f"stsbook-frame-{first_index + i}")
        images.append(img)
    stack = w.Stack(images, selected_index=start, layout=w.Layout(**layout))
    if kind is not None:
        stack.add_class(f"stsbook-{kind}-frames")
    return stack


def _wanted(phone):
    """``phone`` where the phone frames will be served (the book build), else None."""
    from stsbook.figures import web

    return phone if web.phone_layouts_wanted() else None


def _selection_slider(labels, start, description):
    """The kernel-free explorers' slider: one label per frame, linked in the browser."""
    w = widgets()
    return w.SelectionSlider(options=labels, value=labels[start], description=description,
                             continuous_update=True, style={"description_width": "initial"},
                             layout=w.Layout(width="min(100%, 560px)"))


def _labels(values, label, name):
    """Readouts of ``values`` (distinct, at least two) and the checked list of values."""
    values = list(values)
    if len(values) < 2:
        raise ValueError(f"{name} must hold at least 2 frames (got {len(values)})")
    labels = [(label or (lambda v: f"{v:g}"))(v) for v in values]
    if len(set(labels)) != len(labels):
        raise ValueError(f"the readouts of {name} must be distinct for every frame (got {labels})")
    return values, labels


def frame_explorer(render, values, description, label=None, initial=None, dpi=72,
                   max_width="900px", phone="rows", phone_columns=1):
    """A slider that flips between figures pre-rendered at ``values``; works without a kernel.

    Parameters
    ----------
    render : callable
        ``render(value) -> matplotlib.figure.Figure``.
    values : sequence
        Parameter values, one frame each (at least 2).
    description : str
        Slider label (plain text, e.g. ``"A0/lc"``).
    label : callable, optional
        ``label(value) -> str`` shown as the slider readout (default ``f"{value:g}"``).
    initial : optional
        The value shown first (default: the first).
    dpi : int
        Lowest resolution of the PNG frames. Frames are drawn at no fewer than two pixels per
        CSS pixel of the book's text column (``2 * COLUMN_PX`` across the figure's width), so
        they stay sharp on high-density screens; the static book loads a frame only when the
        slider reaches it.
    max_width : str
        CSS width the frames take at most.
    phone : {"rows", "columns"} or None
        Reading order of the figure's panels in its phone frames: each value's figure, once
        drawn wide, is restyled with its panels stacked (:func:`stsbook.figures.phone_layout`, the
        figures' ``phone=`` option; same data), at two image pixels per CSS pixel of a phone's
        column, into a second ``Stack`` linked to the same slider (:func:`render_frames`). The
        static book shows one of the two stacks by the media query :data:`PHONE_MEDIA` and
        fetches only its frames; Jupyter shows the wide one. ``None``: no phone frames. The
        phone set is made only where the book build asks for it
        (:func:`stsbook.figures.web.phone_layouts_wanted`); elsewhere nobody would see it.
    phone_columns : int
        Columns of the phone grid.

    Returns
    -------
    ipywidgets.VBox
        ``[SelectionSlider, Stack of Image]``, plus the phone ``Stack`` (CSS class
        ``stsbook-phone-frames``, hidden in Jupyter) unless ``phone`` is None; the box has the
        CSS class ``stsbook-frame-explorer``, the wide stack ``stsbook-wide-frames`` and the
        i-th image of each the class ``stsbook-frame-<i>``. ``box.frames`` holds the wide PNG
        bytes, ``box.phone_frames`` the phone ones (empty without), ``box.values`` the values.

    Raises
    ------
    ValueError
        Fewer than two values, or two values with the same readout.
    """
    w = widgets()
    phone = _wanted(phone)
    values, labels = _labels(values, label, "values")
    start = 0 if initial is None else values.index(initial)
    frames, phone_frames = render_frames(render, values, dpi=dpi, phone=phone, phone_columns=phone_columns)
    stack = frame_stack(frames, "wide", start=start, max_width=max_width)
    stacks = [stack] + ([frame_stack(phone_frames, "phone", start=start, max_width=max_width, display="none")]
                        if phone else [])
    slider = _selection_slider(labels, start, description)
    for frame_set in stacks:
        w.jslink((slider, "index"), (frame_set, "selected_index"))
    box = w.VBox([slider, *stacks])
    box.add_class("stsbook-frame-explorer")
    box.frames = frames
    box.phone_frames = phone_frames
    box.values = values
    box.slider = slider
    box.stack = stack
    return box


def frame_grid_explorer(render, outer, inner, descriptions, labels=(None, None), dpi=72,
                        max_width="760px", phone="rows", phone_columns=1):
    """Two sliders over figures pre-rendered on a grid of two parameters; works without a kernel.

    The frames of each ``outer`` value form an inner ``Stack`` switched by the inner slider; an
    outer ``Stack`` of those, switched by the outer slider, is one frame set. As in
    :func:`frame_explorer` there are two sets, wide and phone (:func:`render_frames`), and the
    static book shows and fetches only the one for its screen.

    Parameters
    ----------
    render : callable
        ``render(outer_value, inner_value) -> matplotlib.figure.Figure``.
    outer, inner : sequence
        Values of the two parameters (at least 2 each); one frame per pair.
    descriptions : tuple of str
        Labels of the outer and the inner slider (plain text, e.g. ``("ms/mt", "A0/lc")``).
    labels : tuple of callable or None
        Readouts ``label(value) -> str`` of the outer and the inner values (default ``f"{value:g}"``).
    dpi : int
        Lowest resolution of the wide frames.
    max_width : str
        CSS width the frames take at most.
    phone : {"rows", "columns"} or None
        Reading order of a figure's panels in its phone frames; None: no phone frames. As in
        :func:`frame_explorer`, the phone set is made only for the book build.
    phone_columns : int
        Columns of the phone grid.

    Returns
    -------
    ipywidgets.VBox
        ``[outer slider, inner slider, wide Stack of Stacks]`` plus the phone Stack of Stacks
        (CSS class ``stsbook-phone-frames``, hidden in Jupyter) unless ``phone`` is None. The
        frames are numbered row by row (``stsbook-frame-<i * len(inner) + j>``); ``box.frames``
        and ``box.phone_frames`` hold the PNGs in that order, ``box.values`` the
        ``(outer, inner)`` pairs, ``box.sliders`` the two sliders and ``box.stack`` the wide set.

    Raises
    ------
    ValueError
        Fewer than two values of a parameter, or two values with the same readout.
    """
    w = widgets()
    phone = _wanted(phone)
    outer, outer_labels = _labels(outer, labels[0], "outer")
    inner, inner_labels = _labels(inner, labels[1], "inner")
    pairs = [(a, b) for a in outer for b in inner]
    frames, phone_frames = render_frames(lambda pair: render(*pair), pairs, dpi=dpi, phone=phone,
                                         phone_columns=phone_columns)
    outer_slider = _selection_slider(outer_labels, 0, descriptions[0])
    inner_slider = _selection_slider(inner_labels, 0, descriptions[1])
    n = len(inner)

    def frame_set(pngs, kind, **layout):
        stacks = [frame_stack(pngs[i * n:(i + 1) * n], None, max_width=max_width, first_index=i * n)
                  for i in range(len(outer))]
        for stack in stacks:
            w.jslink((inner_slider, "index"), (stack, "selected_index"))
        sets = w.Stack(stacks, selected_index=0, layout=w.Layout(**layout))
        sets.add_class(f"stsbook-{kind}-frames")
        w.jslink((outer_slider, "index"), (sets, "selected_index"))
        return sets

    stack = frame_set(frames, "wide")
    sets = [stack] + ([frame_set(phone_frames, "phone", display="none")] if phone else [])
    box = w.VBox([outer_slider, inner_slider, *sets])
    box.add_class("stsbook-frame-explorer")
    box.frames = frames
    box.phone_frames = phone_frames
    box.values = pairs
    box.sliders = (outer_slider, inner_slider)
    box.stack = stack
    return box
