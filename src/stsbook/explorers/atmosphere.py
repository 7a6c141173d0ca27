r"""Sliders of the Fig. 4 section: the rotating atmosphere and forced plus parametric roll.

:func:`fig4_static_explorer` (pre-rendered frames across inclination, works in the static HTML) and
:class:`Fig4Live` (inclination, tether diameter and density scale, live in a kernel).
"""
from __future__ import annotations

import time

from matplotlib.figure import Figure

from stsbook.environment import atmosphere as A
from stsbook.environment.forced_roll import fig4_case
from stsbook.explorers.base import frame_explorer, observe, slider_options, widgets
from stsbook.figures.atmosphere_figs import draw_fig4_case

__all__ = ["fig4_static_explorer", "Fig4Live", "live_numbers"]


def fig4_static_explorer(inclinations=(0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0), amplitude_ratio=0.2,
                         *, orbits=12, dpi=72):
    r"""Static explorer of the paper's Fig. 4 across the orbit inclination (roll with and without the rotating atmosphere).

    Parameters
    ----------
    inclinations : sequence of float
        The frames' orbit inclinations, degrees.
    amplitude_ratio : float
        :math:`A_0/l_c` at the paper's :math:`\Omega = 4`, :math:`m_s/m_t = 0.01`.
    orbits : float
        Run length, in orbits.
    dpi : int
        Lowest resolution of the frames.

    Returns
    -------
    ipywidgets.VBox
        The Fig. 4 roll histories under an inclination slider, one pre-rendered frame a value
        (:func:`~stsbook.explorers.base.frame_explorer`).
    """
    def render(inc):
        fig = Figure(figsize=(6.4, 3.8), layout="constrained")
        ax = fig.add_subplot()
        c = fig4_case(4.0, 0.01, amplitude_ratio, orbits=orbits, model=A.PAPER_DRAG.with_(inclination_deg=inc))
        s = c.speedup(1.0)
        draw_fig4_case(ax, c, f"i = {inc:g}°, A0/lc = {amplitude_ratio:g}: to 1° "
                               f"{'—' if s is None else f'{s:.3g}× sooner'}")
        ax.legend(fontsize=7, loc="lower right")
        return fig

    return frame_explorer(render, list(inclinations), "inclination (deg)", label=lambda v: f"{v:g}°",
                          initial=inclinations[-1], dpi=dpi, max_width="680px")


def live_numbers(inclination_deg=90.0, tether_diameter_mm=None, density_scale=1.0, amplitude_ratio=0.2,
                 *, orbits=12, normalisation="dynamics"):
    r"""The numbers the live Fig. 4 explorer shows, also usable without widgets.

    At the paper's :math:`\Omega = 4`, :math:`m_s/m_t = 0.01`, roll from 0.02 deg
    (:func:`stsbook.environment.forced_roll.fig4_case`).

    Parameters
    ----------
    inclination_deg : float
        Orbit inclination, degrees.
    tether_diameter_mm : float, optional
        Tether diameter, mm (default: the paper's drag model's).
    density_scale : float
        Factor on the USSA 1976 density.
    amplitude_ratio : float
        :math:`A_0/l_c`.
    orbits : float
        Run length, in orbits.
    normalisation : str
        Inertia dividing the torque (:data:`stsbook.environment.forced_roll.NORMALISATIONS`).

    Returns
    -------
    dict
        ``case`` (the :class:`~stsbook.environment.forced_roll.Fig4Case`), then the case's
        ``as_dict(series=False)``: among others ``forcing_first_harmonic_deg``,
        ``forced_amplitude`` (deg), ``orbits_to_1deg_free``, ``orbits_to_1deg_atm`` (``None`` when
        1 deg is not reached), ``speedup_1deg`` and ``e_folding_orbits``.
    """
    changes = {"inclination_deg": inclination_deg, "density_scale": density_scale}
    if tether_diameter_mm is not None:
        changes["tether_diameter_m"] = tether_diameter_mm * 1e-3
    c = fig4_case(4.0, 0.01, amplitude_ratio, orbits=orbits, model=A.PAPER_DRAG.with_(**changes),
                  normalisation=normalisation)
    return {"case": c, **c.as_dict(series=False)}


class Fig4Live:
    r"""Live explorer of Fig. 4 (a running kernel): inclination, tether diameter and density scale sliders.

    Each change recomputes the drag forcing (Gauss-Legendre along the tether, one orbit of
    torques), the exact one-orbit map and both roll histories, and redraws one persistent figure.

    Parameters
    ----------
    amplitude_ratio : float
        :math:`A_0/l_c` at :math:`\Omega = 4`, :math:`m_s/m_t = 0.01`.
    orbits : float
        Run length, in orbits.
    dpi : int
        Resolution of the redrawn PNG.

    Attributes
    ----------
    widget : ipywidgets.VBox
        Display this.
    inclination, diameter, density_scale : ipywidgets sliders
        Degrees, mm, factor on the density.
    last_update_seconds : float
        Wall time of the last update.
    numbers : dict
        Output of :func:`live_numbers` for the current sliders.
    """

    def __init__(self, amplitude_ratio=0.2, *, orbits=12, dpi=72):
        from stsbook.figures.web import to_png

        w = widgets()

        self._to_png = to_png
        self.amplitude_ratio, self.orbits, self.dpi = amplitude_ratio, orbits, dpi
        style = slider_options("11em")
        self.inclination = w.FloatSlider(value=90.0, min=0.0, max=180.0, step=1.0,
                                         description="inclination (deg)", **style)
        d0 = A.PAPER_DRAG.tether_diameter_m * 1e3
        self.diameter = w.FloatLogSlider(value=d0, base=10, min=-1, max=1, step=0.02, readout_format=".3g",
                                         description="tether diameter (mm)", **style)
        self.density_scale = w.FloatLogSlider(value=1.0, base=10, min=-1, max=1, step=0.02,
                                              readout_format=".3g", description="density scale", **style)
        self.image = w.Image(format="png", layout=w.Layout(width="100%", max_width="680px"))
        self.table = w.HTML()
        self.widget = w.VBox([self.inclination, self.diameter, self.density_scale, self.image, self.table])
        self.widget.add_class("stsbook-fig4-live")
        self._fig = Figure(figsize=(6.4, 3.8), layout="constrained")
        self._ax = self._fig.add_subplot()
        self.last_update_seconds = float("nan")
        observe((self.inclination, self.diameter, self.density_scale), self.update)
        self.update()

    def update(self):
        """Recompute :func:`live_numbers` for the current sliders and redraw."""
        t = time.perf_counter()
        self.numbers = live_numbers(float(self.inclination.value), float(self.diameter.value),
                                    float(self.density_scale.value), self.amplitude_ratio, orbits=self.orbits)
        n = self.numbers
        self._ax.clear()
        s = n["speedup_1deg"]
        draw_fig4_case(self._ax, n["case"], f"i = {self.inclination.value:g}°: to 1° "
                                             f"{'—' if s is None else f'{s:.3g}× sooner'}")
        self._ax.legend(fontsize=7, loc="lower right")
        self.image.value = self._to_png(self._fig, dpi=self.dpi)

        def fmt(v):
            return "never" if v is None else f"{v:.4g}"

        rows = [("forcing, 1st harmonic (deg)", fmt(n["forcing_first_harmonic_deg"])),
                ("forced amplitude alone (deg)", fmt(n["forced_amplitude"])),
                ("orbits to 1°, parametric only", fmt(n["orbits_to_1deg_free"])),
                ("orbits to 1°, with atmosphere", fmt(n["orbits_to_1deg_atm"])),
                ("speed-up to 1°", fmt(s)),
                ("e-folding time (orbits), both", fmt(n["e_folding_orbits"]))]
        self.table.value = "<table>" + "".join(f"<tr><td>{a}</td><td><b>{b}</b></td></tr>"
                                               for a, b in rows) + "</table>"
        self.last_update_seconds = time.perf_counter() - t
