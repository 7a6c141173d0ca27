"""Tests of the book's paper-chapter figures (stsbook.figures geometry_figs, stability_figs, roll_figs).

Each figure must render, be registered under its name, and draw what it claims:
the Fig. 2 tongue edges must sit where scipy's Mathieu characteristic values put them,
the Fig. 3 envelope must grow at the perturbation-theory rate, and the days axis must
follow Kepler's third law. Expected values come from scipy.special or closed forms,
not from the code under test.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from matplotlib.figure import Figure
from scipy.special import mathieu_a, mathieu_b

from stsbook.figures import load_all, roll_figs, stability_figs, web
from stsbook.physical import PAPER_ALTITUDE_M, orbits_to_days
from stsbook.roll.mathieu import tongue_width_asymptotic

NAMES = ["fig1-geometry", "mode-shape", "ince-strutt", "fig2-stability-chart",
         "fig3-roll-divergence", "tongue-widths", "efolding-vs-mass"]


def test_all_book_figures_registered():
    reg = load_all()
    for name in NAMES:
        assert name in reg, name
        assert reg[name].figure_name == name


@pytest.mark.parametrize("name", ["fig1-geometry", "mode-shape", "tongue-widths"])
def test_cheap_figures_render_to_png(name):
    fig = load_all()[name]()
    assert isinstance(fig, Figure)
    png = web.to_png(fig, dpi=40)
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 2000


def _lines_xy(ax):
    return [(np.asarray(ln.get_xdata(), float), np.asarray(ln.get_ydata(), float))
            for ln in ax.get_lines()]


def test_fig2_edges_match_scipy_mathieu():
    amp = 0.05
    fig = stability_figs.fig2_stability_chart(amplitude_ratio=amp, n=40, curve_points=5, orders=(1, 2))
    ax_b = fig.axes[1]        # zoom on Omega = 4: two edge lines over ms/mt
    lines = _lines_xy(ax_b)
    assert len(lines) == 2
    for (om, mu), kind in zip(lines, ("a", "b")):
        for o, m in zip(om, mu):
            B = 6 * amp / (math.pi * (3 * m + 1))
            ref = mathieu_a(1, 2 * B / o) if kind == "a" else mathieu_b(1, 2 * B / o)
            assert abs(16 / o**2 - ref) < 1e-9


def test_fig2_zoom_at_two_is_in_ppm_and_contains_two():
    fig = stability_figs.fig2_stability_chart(amplitude_ratio=0.01, n=30, curve_points=4, orders=(1, 2))
    ax_c = fig.axes[2]
    lo, hi = ax_c.get_xlim()
    assert lo < 0 < hi and hi - lo < 1e3           # (Omega - 2) * 1e6 window
    (x_lo, _), (x_hi, _) = _lines_xy(ax_c)
    assert np.all(x_lo < 0) and np.all(x_hi > 0)   # the tongue contains Omega = 2 exactly


def test_fig2_rejects_bad_amplitude():
    with pytest.raises(ValueError, match="amplitude_ratio"):
        stability_figs.fig2_stability_chart(amplitude_ratio=1.5)


def test_fig3_envelope_grows_at_perturbation_rate():
    # At Omega = 4 and small B0, sigma ~ B0/2 per radian (first-order perturbation theory).
    amp, mu = 0.01, 0.01
    fig = roll_figs.fig3_roll_divergence(amplitudes=(amp,), orbits=5.0, mass_ratio=mu)
    top = fig.axes[0]
    t, env = _lines_xy(top)[1]                  # [phi, +envelope, -envelope]
    rate = np.polyfit(t * 2 * np.pi, np.log(env), 1)[0]
    B = 6 * amp / (math.pi * (3 * mu + 1))
    assert abs(rate / (B / 2) - 1) < 0.01


def test_fig3_stable_point_has_no_envelope():
    fig = roll_figs.fig3_roll_divergence(omega=3.0, amplitudes=(0.01,), orbits=2.0)
    assert len(fig.axes[0].get_lines()) == 1
    assert "stable" in fig.axes[0].get_title()


def test_tongue_width_asymptote_against_scipy():
    for n in (1, 2, 3, 4):
        q = 0.02
        exact = mathieu_a(n, q) - mathieu_b(n, q)
        assert abs(tongue_width_asymptotic(n, q) / exact - 1) < 1e-2


def test_days_follow_kepler():
    period = 2 * math.pi * math.sqrt((6378137.0 + PAPER_ALTITUDE_M) ** 3 / 3.986004418e14)
    assert orbits_to_days(10.0) == pytest.approx(10 * period / 86400, rel=1e-9)


def test_efolding_vs_mass_curves_follow_b0_scaling():
    # e-folding at Omega = 4 ~ 1/(pi B0) orbits, B0 = 6 A/(pi (3 mu + 1)); printed variant 4x longer.
    mus = np.array([0.01, 0.1, 1.0])
    fig = stability_figs.fig_efolding_vs_mass(mass_ratios=mus, omegas=(4.0,))
    (x1, y1), (x2, y2) = _lines_xy(fig.axes[0])
    B = 6 * 0.01 / (math.pi * (3 * mus + 1))
    assert np.allclose(y1, 1 / (math.pi * B), rtol=1e-2)
    assert np.allclose(y2, 4 / (math.pi * B), rtol=1e-2)


def test_ince_strutt_marks_the_path_points():
    fig = stability_figs.fig_ince_strutt(cases=((0.01, 0.2),), zoom=False)
    ax = fig.axes[0]
    dots = [ln for ln in ax.get_lines() if ln.get_marker() == "o"]
    got = sorted((float(d.get_xdata()[0]), float(d.get_ydata()[0])) for d in dots)
    B = 6 * 0.2 / (math.pi * 1.03)
    want = sorted((2 * B / om, 16 / om**2) for om in (4.0, 2.0, 4.0 / 3.0))
    assert np.allclose(got, want, rtol=1e-12)


def test_to_png_lives_in_web_only():
    # an encoding helper, not a figure: one home (the explorers import it from web)
    assert not hasattr(roll_figs, "to_png")
    assert web.to_png.__module__ == "stsbook.figures.web"


# ------------------------------------------------------------------- Fig. 3 past the crossover


def _crossover_orbits(omega, mass_ratio, amplitude_ratio, phi0=1.0):
    r"""Orbit at which the growing Floquet part of a run from (phi0, 0) overtakes the decaying
    part, from a DOP853 monodromy of phi'' + [4 - B0 Omega sin(Omega tau)] phi = 0 (independent
    of stsbook): each part's largest roll over the first period, the exponential taken out,
    P_g e^{sigma tau} = P_d e^{-sigma tau}."""
    from scipy.integrate import solve_ivp

    b = 6 * amplitude_ratio / (math.pi * (3 * mass_ratio + 1))
    period = 2 * math.pi / omega

    def run(x0, dense=False):
        s = solve_ivp(lambda t, y: [y[1], -(4 - b * omega * math.sin(omega * t)) * y[0]],
                      (0, period), x0, method="DOP853", rtol=1e-12, atol=1e-14, dense_output=dense)
        return s

    m = np.column_stack([run([1.0, 0.0]).y[:, -1], run([0.0, 1.0]).y[:, -1]])
    lam, vec = np.linalg.eig(m)
    lam, vec = lam.real, vec.real
    g, d = (0, 1) if abs(lam[0]) > abs(lam[1]) else (1, 0)
    sigma = math.log(abs(lam[g])) / period                     # per radian
    c = np.linalg.solve(vec, [phi0, 0.0])
    t = np.linspace(0, period, 2001)
    p_g = np.max(np.abs(run(c[g] * vec[:, g], True).sol(t)[0]) * np.exp(-sigma * t))
    p_d = np.max(np.abs(run(c[d] * vec[:, d], True).sol(t)[0]) * np.exp(sigma * t))
    return math.log(p_d / p_g) / (2 * sigma) / (2 * math.pi)


def test_the_independent_crossover_is_the_chapters_43_orbits():
    assert 42 < _crossover_orbits(4.0, 0.01, 0.01) < 45      # "about 43 orbits" in the text


@pytest.mark.parametrize("amplitudes, orbits", [((0.01, 0.2), "default"), ((0.005,), None)])
def test_fig3_runs_past_the_crossover_of_the_growing_mode(amplitudes, orbits):
    """The run at A0/lc = 0.01 first shrinks; a figure that stops before its growing mode
    overtakes (at 40 orbits, say) shows a decaying roll beside a caption about divergence.
    Each column must run to at least twice the crossover (the explorer's frames: orbits=None)."""
    kw = {} if orbits == "default" else {"orbits": orbits}
    fig = roll_figs.fig3_roll_divergence(amplitudes=amplitudes, **kw)
    for j, amp in enumerate(amplitudes):
        t, _ = _lines_xy(fig.axes[j])[0]                    # the top row: phi(t)
        cross = _crossover_orbits(4.0, 0.01, amp)
        assert t[-1] >= 2 * cross, (amp, t[-1], cross)


# ------------------------------------------------------------------- Fig. 2 (a): every tongue seen


@pytest.mark.parametrize("layout", ["wide", "stacked"])
def test_fig2_overview_marks_every_tongue_it_labels(layout):
    """Panel (a) edges the tongues n = 1, 2, 3 in black, but at A0/lc = 0.01 the tongue at
    Omega = 2 is ~1e-6 wide (a hairline's millionth): each tongue it labels needs a mark a
    reader sees, at Omega = 4/n, inside the axes."""
    fig = load_all()["fig2-stability-chart"](n=30, curve_points=4, layout=layout)
    fig.draw_without_rendering()
    ax = fig.axes[0]
    labelled = sorted(int(t.get_text().strip("$").split("=")[1]) for t in ax.texts
                      if t.get_text().startswith("$n="))
    assert labelled == [1, 2, 3]                                  # what the caption claims
    box = ax.bbox
    for k in labelled:
        marks = []
        for ln in ax.get_lines():
            if ln.get_marker() in ("None", "", " ", None) or ln.get_markersize() < 4:
                continue
            for x, y in ln.get_transform().transform(np.column_stack([ln.get_xdata(), ln.get_ydata()])):
                om = ax.transData.inverted().transform((x, y))[0]
                if abs(om - 4 / k) < 1e-9 and box.x0 < x < box.x1 and box.y0 < y < box.y1:
                    marks.append(ln)
        assert marks, f"no visible mark at Omega = 4/{k}"
