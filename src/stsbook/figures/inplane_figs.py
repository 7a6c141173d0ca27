r"""Figures and sliders of the chapter "Beyond the paper: coupled pitch-length stability".

Registered names (``stsbook figures --list``):

=============================  ===============================================================
``inplane-chart``              growth rate over (Omega, ms/mt) for three tension laws, with the
                               predicted resonance families (Omega = 2 w_i / k, (w_i + w_j) / k)
``inplane-critical-amplitude`` smallest A0/lc that destabilises pitch-length, per Omega
``inplane-forced-response``    amplitude of the periodic forced pitch and length response
``inplane-multipliers``        the four Floquet multipliers against the unit circle
=============================  ===============================================================

Their sliders live in :mod:`stsbook.explorers.inplane` (which draws with :func:`fig_inplane_scan` and
:func:`draw_multipliers`); :func:`draw_inplane_chart` draws one panel of the chart.
"""
from __future__ import annotations

import numpy as np

from stsbook.inplane.chart import critical_amplitude, growth_scan, inplane_chart
from stsbook.inplane.floquet import floquet_inplane
from stsbook.inplane.forced import forced_amplitudes
from stsbook.inplane import resonances as rs
from stsbook.inplane.control import ref4_law, rupp_law, stiffness_only_law
from stsbook.figures import figure
from stsbook.figures.style import new_figure

__all__ = ["LAW_FACTORIES", "fig_inplane_chart", "fig_inplane_critical_amplitude",
           "fig_inplane_forced_response", "fig_inplane_multipliers", "fig_inplane_scan",
           "draw_inplane_chart", "draw_multipliers"]


#: Laws drawn side by side: name -> callable mass_ratio -> TensionLaw.
LAW_FACTORIES = {
    "stiffness only (k2 = 0)": stiffness_only_law,
    "Rupp (Ref. 2 form)": rupp_law,
    "LQR (Ref. 4 form)": ref4_law,
}


def _family_points(mass_ratios, factory, orders=(1, 2), omega_max=8.0, min_frequency=0.2):
    """Predicted resonance centres as (omega, mu, order, kind) tuples, one per mass ratio and family."""
    pts = []
    for mu in mass_ratios:
        law = factory(mu)
        freqs = rs.natural_frequencies(mu, law=law).imag
        if np.any((freqs > 1e-9) & (freqs < min_frequency)):
            continue  # a barely oscillating (overdamped) pair: its families are not drawn
        for r in rs.predicted_resonances(mu, law=law, orders=orders, omega_max=omega_max):
            pts.append((r.omega, mu, r.order, r.kind))
    return pts


def draw_inplane_chart(ax, chart, *, resonances=(), title=None, colorbar=True):
    r"""Growth per orbit over an :class:`~stsbook.inplane.chart.InplaneChart`, with predicted resonances.

    Colour: :math:`2\pi` x the growth rate (red: growing, blue: decaying, symmetric about 0);
    red contour: the unstable region; black dots and crosses: predicted centres of order
    :math:`k = 1` and 2 (principal and sum families), grey plus signs: the difference family
    :math:`k = 1`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    chart : stsbook.inplane.chart.InplaneChart
    resonances : sequence of (float, float, int, str)
        Predicted centres ``(omega, mass_ratio, order, kind)``, ``kind`` as in
        :class:`stsbook.inplane.resonances.Resonance` (``"principal"``, ``"sum"``,
        ``"difference"``).
    title : str, optional
        First line of the title (the law); the second gives :math:`A_0/l_c`.
    colorbar : bool
        Add a labelled colour bar beside ``ax``.

    Returns
    -------
    matplotlib.collections.QuadMesh
        The colour map.
    """
    om, mus = chart.omega, chart.mass_ratio
    g = chart.growth_rate * 2 * np.pi
    vmax = max(abs(np.nanmin(g)), abs(np.nanmax(g)), 1e-6)
    mesh = ax.pcolormesh(om, mus, g, shading="nearest", cmap="RdBu_r", vmin=-vmax, vmax=vmax,
                         rasterized=True)
    if chart.unstable.any():
        ax.contour(om, mus, chart.unstable.astype(float), [0.5], colors="red", linewidths=0.9)
    for order, marker in ((1, "o"), (2, "x")):
        sel = [(w, m) for w, m, k, kd in resonances if k == order and kd != "difference"]
        if sel:
            w, m = np.array(sel).T
            ax.plot(w, m, marker, ms=2.0, color="k", ls="none", label=f"predicted, k = {order}")
    sel = [(w, m) for w, m, k, kd in resonances if kd == "difference" and k == 1]
    if sel:
        w, m = np.array(sel).T
        ax.plot(w, m, "+", ms=2.5, color="0.45", ls="none", label="difference, k = 1")
    ax.set_xlim(om[0], om[-1])
    head = "" if title is None else f"{title}\n"
    ax.set_title(f"{head}A0/lc = {chart.amplitude_ratio:g}", fontsize=9)
    ax.set_xlabel(r"$\Omega = \omega/\omega_c$")
    if colorbar:
        ax.figure.colorbar(mesh, ax=ax, label="growth per orbit", shrink=0.85)
    return mesh


@figure("inplane-chart", phone="rows")
def fig_inplane_chart(amplitude_ratio=0.05, omega_range=(0.5, 7.0), mass_range=(0.0, 3.0),
                      n_omega=160, n_mass=22, steps=96, laws=None):
    r"""Largest Floquet exponent (per orbit) over :math:`(\Omega, m_s/m_t)`, one panel per law.

    Red contours enclose the unstable points. Black markers: predicted resonance centres from
    the unforced closed-loop frequencies :math:`\omega_i(m_s/m_t)` -- dots :math:`k = 1`
    (:math:`2\omega_i`, :math:`\omega_1 + \omega_2`), crosses :math:`k = 2`
    (:math:`\omega_i`, :math:`(\omega_1 + \omega_2)/2`); grey plus signs the difference family
    :math:`\omega_2 - \omega_1`.

    Parameters
    ----------
    amplitude_ratio : float
        :math:`A_0/l_c`.
    omega_range, mass_range : (float, float)
        Extent in :math:`\Omega` and :math:`m_s/m_t`.
    n_omega, n_mass : int
        Grid points along each.
    steps : int
        RK4 steps per forcing period (:func:`stsbook.inplane.chart.inplane_chart`).
    laws : dict, optional
        Panel title -> callable ``mass_ratio -> TensionLaw`` (default :data:`LAW_FACTORIES`).

    Returns
    -------
    matplotlib.figure.Figure
        Built without pyplot (registered: fitted to the book's column).
    """
    laws = laws or LAW_FACTORIES
    om = np.linspace(*omega_range, n_omega)
    mus = np.linspace(*mass_range, n_mass)
    # numerics: one chart per law, and the resonance centres predicted from its frequencies
    panels = [(title, inplane_chart(om, mus, amplitude_ratio, law=factory, steps=steps),
               _family_points(mus, factory, omega_max=omega_range[1]))
              for title, factory in laws.items()]
    fig = new_figure((4.2 * len(laws), 3.8))
    axes = np.atleast_1d(fig.subplots(1, len(laws), sharey=True))
    for ax, (title, ch, pts) in zip(axes, panels):
        draw_inplane_chart(ax, ch, resonances=pts, title=title)
    axes[0].set_ylabel(r"$m_s/m_t$")
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncol=3)
    return fig


@figure("inplane-critical-amplitude", phone="rows")
def fig_inplane_critical_amplitude(mass_ratios=(0.01, 0.5, 2.0), omega_range=(0.5, 8.0), n_omega=40,
                                   steps=96, iterations=14):
    r"""Smallest :math:`A_0/l_c` at which pitch-length turns unstable, against :math:`\Omega`.

    LQR (Ref. 4 form) solid, Rupp (Ref. 2 form) dashed; the grey line is the paper's
    :math:`A_0/l_c = 0.01`. Curves stop where no amplitude below
    :math:`\min(0.9\,a_{max}, 0.99)` destabilises (:func:`stsbook.inplane.chart.critical_amplitude`).

    Parameters
    ----------
    mass_ratios : sequence of float
        :math:`m_s/m_t`, one colour each.
    omega_range : (float, float)
        :math:`\Omega` extent.
    n_omega : int
        Points in :math:`\Omega`.
    steps : int
        RK4 steps per forcing period (:func:`stsbook.inplane.chart.inplane_chart`).
    iterations : int
        Bisection steps in :math:`A_0/l_c` (:func:`stsbook.inplane.chart.critical_amplitude`).

    Returns
    -------
    matplotlib.figure.Figure
        Built without pyplot (registered: fitted to the book's column).
    """
    om = np.linspace(*omega_range, n_omega)
    fig = new_figure((6.4, 3.8))
    ax = fig.add_subplot()
    for law, ls in (("ref4", "-"), ("rupp", "--")):
        OM, MU = np.meshgrid(om, np.asarray(mass_ratios, float))
        ac = critical_amplitude(OM, MU, law=law, steps=steps, iterations=iterations)
        for i, mu in enumerate(mass_ratios):
            ax.plot(om, np.where(np.isfinite(ac[i]), ac[i], np.nan), ls, color=f"C{i}",
                    label=f"{'LQR' if law == 'ref4' else 'Rupp'}, ms/mt = {mu:g}")
    ax.axhline(0.01, color="0.5", lw=0.8)
    ax.set_yscale("log")
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, 0.006), hi)  # the paper's line and its label inside the axes
    ax.text(0.02, 0.0105, "paper: A0/lc = 0.01", fontsize=7, color="0.4", va="bottom",
            transform=ax.get_yaxis_transform())  # x in axes fractions: the curves set the x range
    ax.set_xlabel(r"$\Omega = \omega/\omega_c$")
    ax.set_ylabel(r"critical $A_0/l_c$")
    ax.legend(fontsize=7, ncol=2)
    return fig


@figure("inplane-forced-response", phone="rows")
def fig_inplane_forced_response(mass_ratios=(0.01, 2.0), amplitude_ratio=0.01, omega_range=(0.3, 8.0),
                                n_omega=120, law="ref4", steps=192):
    r"""Periodic forced response: :math:`\max|\theta|` (deg) and :math:`\max|\epsilon|` against :math:`\Omega`.

    The forcing is the Coriolis force of the vibrating tether (length) and the gravity-gradient
    torque of its displaced mass (pitch); its peaks sit at the closed-loop frequencies.

    Parameters
    ----------
    mass_ratios : sequence of float
        :math:`m_s/m_t`, one colour each.
    amplitude_ratio : float
        :math:`A_0/l_c` (the response is proportional to it).
    omega_range : (float, float)
        :math:`\Omega` extent.
    n_omega : int
        Points in :math:`\Omega`.
    law : str or stsbook.inplane.control.TensionLaw
        Tension control law: ``"ref4"``, ``"rupp"`` or a law
        (:func:`stsbook.inplane.pitch_length.resolve_law`).
    steps : int
        RK4 steps per forcing period (:func:`stsbook.inplane.forced.forced_amplitudes`).

    Returns
    -------
    matplotlib.figure.Figure
        Built without pyplot (registered: fitted to the book's column).
    """
    om = np.linspace(*omega_range, n_omega)
    fig = new_figure((7.0, 3.6))
    ax_t, ax_e = fig.subplots(1, 2)
    for i, mu in enumerate(mass_ratios):
        e, th = forced_amplitudes(om, mu, amplitude_ratio, law=law, steps=steps)
        ax_t.plot(om, np.degrees(th), color=f"C{i}", label=f"ms/mt = {mu:g}")
        ax_e.plot(om, e, color=f"C{i}", label=f"ms/mt = {mu:g}")
        for lam in rs.natural_frequencies(mu, law=law):
            if lam.imag > 1e-9:
                ax_t.axvline(lam.imag, color=f"C{i}", lw=0.6, ls=":")
    ax_t.set_ylabel(r"pitch amplitude $\max|\theta|$ (deg)")
    ax_e.set_ylabel(r"length amplitude $\max|\epsilon|$")
    for ax in (ax_t, ax_e):
        ax.set_xlabel(r"$\Omega$")
        ax.legend(fontsize=7)
    fig.suptitle(f"forced response, {law} gains, A0/lc = {amplitude_ratio:g}", fontsize=9)
    return fig


def draw_multipliers(ax, result, title=None):
    """Draw the four Floquet multipliers of ``result`` against the unit circle on ``ax``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Drawn with equal aspect; multipliers outside the circle in red.
    result : stsbook.inplane.floquet.InplaneFloquet
        Of :func:`stsbook.inplane.floquet.floquet_inplane`.
    title : str, optional
        Axes title.
    """
    t = np.linspace(0, 2 * np.pi, 300)
    ax.plot(np.cos(t), np.sin(t), color="0.6", lw=0.8)
    s = result.multipliers
    colors = ["C3" if abs(v) > 1 + 1e-9 else "C0" for v in s]
    ax.scatter(s.real, s.imag, c=colors, zorder=3)
    lim = max(1.15, 1.1 * float(np.max(np.abs(s))))
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.axhline(0, color="0.85", lw=0.5)
    ax.axvline(0, color="0.85", lw=0.5)
    ax.set_xlabel("Re s")
    ax.set_ylabel("Im s")
    if title:
        ax.set_title(title, fontsize=9)


@figure("inplane-multipliers", phone="rows")
def fig_inplane_multipliers(omega=5.3, mass_ratio=0.0, amplitude_ratios=(0.0, 0.1, 0.3), law="ref4"):
    r"""The four multipliers against the unit circle as A0/lc grows (red: outside).

    Parameters
    ----------
    omega : float
        :math:`\Omega`.
    mass_ratio : float
        :math:`m_s/m_t`.
    amplitude_ratios : sequence of float
        :math:`A_0/l_c`, one panel each.
    law : str or stsbook.inplane.control.TensionLaw
        Tension control law: ``"ref4"``, ``"rupp"`` or a law
        (:func:`stsbook.inplane.pitch_length.resolve_law`).

    Returns
    -------
    matplotlib.figure.Figure
        Built without pyplot (registered: fitted to the book's column).
    """
    fig = new_figure((3.2 * len(amplitude_ratios), 3.3))
    axes = np.atleast_1d(fig.subplots(1, len(amplitude_ratios)))
    for ax, a in zip(axes, amplitude_ratios):
        r = floquet_inplane(omega, mass_ratio, a, law=law)
        draw_multipliers(ax, r, f"Ω = {omega:g}, ms/mt = {mass_ratio:g}, A0/lc = {a:g}")
    return fig


def fig_inplane_scan(mass_ratio, amplitude_ratio, *, n=300, steps=128):
    r"""Largest exponent per orbit against Omega for the three laws of :data:`LAW_FACTORIES`.

    Parameters
    ----------
    mass_ratio : float
        :math:`m_s/m_t`.
    amplitude_ratio : float
        :math:`A_0/l_c`.
    n : int
        Points in :math:`\Omega` over [0.5, 8].
    steps : int
        RK4 steps per forcing period.

    Returns
    -------
    matplotlib.figure.Figure
        Built without pyplot (registered: fitted to the book's column).
    """
    om, g = growth_scan(mass_ratio, amplitude_ratio, laws=LAW_FACTORIES, n=n, steps=steps)
    fig = new_figure((6.4, 3.4))
    ax = fig.add_subplot()
    for i, (name, y) in enumerate(g.items()):
        ax.plot(om, y, color=f"C{i}", label=name)
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel(r"$\Omega$")
    ax.set_ylabel("largest exponent per orbit")
    ax.set_title(f"ms/mt = {mass_ratio:g}, A0/lc = {amplitude_ratio:g} (above 0: unstable)",
                 fontsize=9)
    ax.legend(fontsize=7)
    return fig
