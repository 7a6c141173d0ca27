r"""Sliders of the chapter "Beyond the paper: coupled pitch-length stability".

:class:`InplaneExplorer` (live, a running kernel: gains, ms/mt, A0/lc, Omega) and
:func:`inplane_static_explorer` (pre-rendered frames across A0/lc, works in static HTML).
"""
from __future__ import annotations

import time

import numpy as np
from matplotlib.figure import Figure

from stsbook.explorers.base import (amplitude_slider, frame_explorer, mass_ratio_slider, observe, slider_options,
                                    widgets)
from stsbook.figures.inplane_figs import draw_multipliers, fig_inplane_scan
from stsbook.inplane import pitch_length as ip
from stsbook.inplane.chart import inplane_chart
from stsbook.inplane.floquet import floquet_inplane
from stsbook.inplane import resonances as rs
from stsbook.inplane.control import TensionLaw, resolve_law, stiffness_only_law

__all__ = ["inplane_static_explorer", "InplaneExplorer", "explorer_numbers"]


def inplane_static_explorer(mass_ratio=0.01, amplitudes=(0.01, 0.05, 0.1, 0.2, 0.3), *,
                            n=150, steps=96, dpi=72):
    r"""Static explorer across :math:`A_0/l_c`: the in-plane growth rate against :math:`\Omega` under three tension laws.

    Parameters
    ----------
    mass_ratio : float
        :math:`m_s/m_t`.
    amplitudes : sequence of float
        The frames' :math:`A_0/l_c`.
    n : int
        Points in :math:`\Omega`.
    steps : int
        RK4 steps per wave period of the vectorised Floquet scan.
    dpi : int
        Lowest resolution of the frames.

    Returns
    -------
    ipywidgets.VBox
        The growth-rate scans under an A0/lc slider, one pre-rendered frame a value
        (:func:`~stsbook.explorers.base.frame_explorer`).
    """
    return frame_explorer(lambda a: fig_inplane_scan(mass_ratio, a, n=n, steps=steps), list(amplitudes),
                          "A0/lc", initial=amplitudes[0], dpi=dpi, max_width="680px")


def explorer_numbers(omega, mass_ratio, amplitude_ratio, *, gains):
    r"""The numbers the in-plane explorer shows, as ``stsbook inplane --gains k1,k2,k3,k4 --json`` prints them.

    Parameters
    ----------
    omega, mass_ratio, amplitude_ratio : float
        The point :math:`\Omega`, :math:`m_s/m_t`, :math:`A_0/l_c` (corrected Eqs. 17-18).
    gains : sequence of float
        :math:`k_1..k_4` of :class:`stsbook.inplane.control.TensionLaw`.

    Returns
    -------
    dict
        :meth:`stsbook.inplane.floquet.InplaneFloquet.as_dict`.
    """
    return floquet_inplane(omega, mass_ratio, amplitude_ratio, law=TensionLaw(*gains)).as_dict()


class InplaneExplorer:
    r"""Live explorer of the in-plane motion: sliders for the gains, :math:`m_s/m_t`, :math:`A_0/l_c` and :math:`\Omega`.

    "Reset gains" loads the LQR (Ref. 4 form), Rupp or stiffness-only gains at the current mass
    ratio. Each change recomputes the four multipliers at the point and a growth-rate scan over
    :math:`\Omega` at the current gains (vectorised RK4), drawn into one persistent figure.

    Parameters
    ----------
    omega, mass_ratio, amplitude_ratio : float
        The starting :math:`\Omega`, :math:`m_s/m_t`, :math:`A_0/l_c`.
    law : str
        Law whose gains the sliders start from, ``"ref4"`` or ``"rupp"``.
    n : int
        Points of the scan in :math:`\Omega`.
    dpi : int
        Resolution of the redrawn PNG.

    Attributes
    ----------
    widget : ipywidgets.VBox
        Display this.
    omega, mass_ratio, amplitude_ratio : ipywidgets sliders
        The point.
    gains : list of four ipywidgets.FloatSlider
        :math:`k_1..k_4`.
    result : stsbook.inplane.floquet.InplaneFloquet
        The Floquet result at the current sliders.
    numbers : dict
        Its ``as_dict()`` (:func:`explorer_numbers`).
    closed_loop : ndarray (4,) complex
        Eigenvalues of the closed-loop matrix at :math:`A_0 = 0` (per radian of orbit).
    last_update_seconds : float
        Wall time of the last update.
    """

    def __init__(self, omega=5.3, mass_ratio=0.01, amplitude_ratio=0.1, *, law="ref4", n=160, dpi=72):
        from stsbook.figures.web import to_png

        w = widgets()

        self._to_png, self.n, self.dpi = to_png, int(n), dpi
        style = slider_options(max_width="480px")
        self.omega = w.FloatSlider(value=omega, min=0.3, max=8.0, step=0.005, readout_format=".3f",
                                   description="Ω = ω/ωc", **style)
        self.mass_ratio = mass_ratio_slider(max(mass_ratio, 1e-3), style)
        self.amplitude_ratio = amplitude_slider(amplitude_ratio, style, max_value=0.4, step=0.002)
        L = resolve_law(law, self.mass_ratio.value)
        names = ("k1 (ε)", "k2 (ε')", "k3 (θ)", "k4 (θ')")
        self.gains = [w.FloatSlider(value=float(g), min=-2.0, max=10.0, step=0.01,
                                    readout_format=".3f", description=nm, **style)
                      for g, nm in zip(L.gains, names)]
        self.reset = w.ToggleButtons(options=["ref4", "rupp", "stiffness only"], value=None,
                                     description="reset gains")
        self.image = w.Image(format="png", layout=w.Layout(width="100%", max_width="820px"))
        self.table = w.HTML()
        self.widget = w.VBox([w.HBox([w.VBox([self.omega, self.mass_ratio, self.amplitude_ratio]),
                                      w.VBox(self.gains)]), self.reset, self.image, self.table])
        self.widget.add_class("stsbook-inplane-explorer")
        self._fig = Figure(figsize=(8.0, 3.4), layout="constrained")
        self._ax_s, self._ax_m = self._fig.subplots(1, 2, width_ratios=[1.7, 1.0])
        self.last_update_seconds = float("nan")
        self._busy = False
        observe([self.omega, self.mass_ratio, self.amplitude_ratio, *self.gains], self.update)
        self.reset.observe(self._on_reset, names="value")
        self.update()

    def _on_reset(self, change):
        if change["new"] is None:
            return
        mu = float(self.mass_ratio.value)
        L = stiffness_only_law(mu) if change["new"] == "stiffness only" else resolve_law(change["new"], mu)
        self._busy = True
        for s, g in zip(self.gains, L.gains):
            s.value = float(np.clip(g, s.min, s.max))
        self._busy = False
        self.reset.value = None
        self.update()

    def params(self):
        """The current slider values.

        Returns
        -------
        tuple
            ``(omega, mass_ratio, amplitude_ratio, [k1, k2, k3, k4])``.
        """
        return (float(self.omega.value), float(self.mass_ratio.value),
                float(self.amplitude_ratio.value), [float(s.value) for s in self.gains])

    def update(self):
        """Recompute the multipliers and the scan for the current sliders and redraw (a failure is shown, not raised)."""
        if self._busy:
            return
        t0 = time.perf_counter()
        omega, mu, a, gains = self.params()
        law = TensionLaw(*gains)
        try:
            self.result = floquet_inplane(omega, mu, a, law=law)
        except ValueError as exc:
            self.table.value = f"<b>{exc}</b>"
            return
        self.numbers = self.result.as_dict()
        self.closed_loop = np.linalg.eigvals(ip.constant_matrix(mu, law=law))
        om = np.linspace(0.3, 8.0, self.n)
        ch = inplane_chart(om, [mu], a, law=law, steps=96)
        ax = self._ax_s
        ax.clear()
        ax.plot(om, 2 * np.pi * ch.growth_rate[0], color="C0")
        ax.axhline(0, color="k", lw=0.6)
        ax.axvline(omega, color="C3", lw=0.8)
        for r in rs.predicted_resonances(mu, law=law, orders=(1,), omega_max=8.0):
            ax.axvline(r.omega, color="0.6", lw=0.6, ls=":")
        ax.set_xlabel("Ω")
        ax.set_ylabel("largest exponent per orbit")
        self._ax_m.clear()
        draw_multipliers(self._ax_m, self.result, "multipliers at Ω")
        self.image.value = self._to_png(self._fig, dpi=self.dpi)
        n = self.numbers
        ef = n["e_folding_orbits"]
        rows = [("multipliers", ", ".join(f"{re:+.4f}{im:+.4f}j" for re, im in n["multipliers"])),
                ("largest |s|", f"{max(n['moduli']):.6f}"),
                ("verdict", "stable" if n["stable"] else f"UNSTABLE, e-folding {ef:.4g} orbits"),
                ("closed loop at A0 = 0", ", ".join(f"{v.real:+.3f}{v.imag:+.3f}j" for v in self.closed_loop))]
        self.table.value = "<table>" + "".join(f"<tr><td>{k}</td><td><b>{v}</b></td></tr>"
                                               for k, v in rows) + "</table>"
        self.last_update_seconds = time.perf_counter() - t0
