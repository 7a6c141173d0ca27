"""Vectorised charts against per-point half-period integration (an independent route)."""
import mpmath as mp
import numpy as np
import pytest

from stsbook.roll.chart import PaperChart, paper_chart, stability_chart
from stsbook.roll.floquet import floquet_roll


def _sample_check(chart, rng, n=25, variant="eq23-with-omega"):
    worst = 0.0
    for _ in range(n):
        i = rng.integers(chart.y.size)
        j = rng.integers(chart.omega.size)
        if chart.y_name == "mass_ratio":
            r = floquet_roll(chart.omega[j], chart.y[i], chart.fixed, variant=variant)
        else:
            r = floquet_roll(chart.omega[j], chart.fixed, chart.y[i], variant=variant)
        worst = max(worst, abs(r.trace - chart.trace[i, j]) / max(1.0, abs(r.trace)))
        assert r.stable == (not np.isfinite(chart.e_folding_orbits[i, j]))
        if not r.stable:
            assert chart.e_folding_orbits[i, j] == pytest.approx(r.e_folding_orbits, rel=1e-6)
    return worst


@pytest.mark.parametrize("amp", [0.01, 0.2, 0.9])
def test_mass_ratio_chart_matches_per_point_integration(amp):
    rng = np.random.default_rng(1)
    c = stability_chart(np.linspace(0.5, 6, 301), np.linspace(0.0, 3, 101), amp)
    assert c.trace.shape == (101, 301)
    assert _sample_check(c, rng) < 1e-9


def test_amplitude_chart_and_printed_variant_match_per_point_integration():
    rng = np.random.default_rng(2)
    c = stability_chart(np.linspace(0.3, 6, 211), mass_ratio=0.05, amplitude_ratio=np.linspace(0, 0.95, 97))
    assert c.y_name == "amplitude_ratio"
    assert _sample_check(c, rng) < 1e-9
    p = stability_chart(np.linspace(0.5, 6, 101), np.linspace(0, 3, 51), 0.3, variant="printed-eq23")
    assert _sample_check(p, rng, variant="printed-eq23") < 1e-9


def test_unstable_points_concentrate_in_tongues():
    # Points sampled in tongues are unstable, and both trace > 2 and trace < -2 occur.
    om = np.array([3.998, 4.0, 4.002, 2.0, 3.0])  # tongue 1 at ms/mt = 2: [3.99727, 4.00273]
    c = stability_chart(om, np.array([0.01, 2.0]), 0.01)
    assert np.all(np.isfinite(c.e_folding_orbits[:, :3]))
    assert np.all(c.trace[:, :3] < -2)
    assert np.all(c.trace[:, 3] > 2)          # Omega = 2 is inside the narrow even tongue
    assert not np.any(np.isfinite(c.e_folding_orbits[:, 4]))


def test_chart_efolding_in_narrow_tongue_against_mpmath():
    # Omega = 2 column at ms/mt = 2, A0/lc = 0.01: trace - 2 ~ 1e-12.
    c = stability_chart(np.array([2.0]), np.array([2.0]), 0.01)
    r = floquet_roll(2.0, 2.0, 0.01)
    with mp.workdps(30):
        a, q = mp.mpf(r.mathieu_a), mp.mpf(r.mathieu_q)
        f = lambda x, y: [y[1], -(a - 2 * q * mp.cos(2 * x)) * y[0]]
        y1 = mp.odefun(f, 0, [mp.mpf(1), mp.mpf(0)])(mp.pi / 2)
        y2 = mp.odefun(f, 0, [mp.mpf(0), mp.mpf(1)])(mp.pi / 2)
        efold = 1 / (2 * mp.acosh(1 + 2 * y1[1] * y2[0]))
    assert c.e_folding_orbits[0, 0] == pytest.approx(float(efold), rel=1e-2)


@pytest.mark.parametrize("kwargs,match", [
    (dict(omega=[0.0, 1.0], mass_ratio=[1.0], amplitude_ratio=0.01), "omega"),
    (dict(omega=[1.0], mass_ratio=[-1.0], amplitude_ratio=0.01), "mass_ratio"),
    (dict(omega=[1.0], mass_ratio=1.0, amplitude_ratio=[1.2]), "amplitude_ratio"),
    (dict(omega=[1.0], mass_ratio=[1.0], amplitude_ratio=[0.1]), "exactly one"),
    (dict(omega=[1.0], mass_ratio=1.0, amplitude_ratio=0.1), "exactly one"),
])
def test_bad_chart_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        stability_chart(**kwargs)


def test_grid_size_limit():
    with pytest.raises(ValueError, match="at most"):
        stability_chart(np.broadcast_to(1.0, (7000,)), np.broadcast_to(1.0, (7000,)), 0.01)


def test_paper_chart_cells_match_per_point_integration():
    """Every chart of Fig. 2 (whole range, both zooms) against half-period integration."""
    rng = np.random.default_rng(7)
    charts = paper_chart(0.2, n=24, orders=(1, 2), curve_points=3)
    assert isinstance(charts, PaperChart)
    for chart in (charts.overview, charts.principal, charts.second):
        assert chart.fixed == 0.2 and chart.y_name == "mass_ratio"
        np.testing.assert_allclose(chart.y, np.linspace(0.0, 3.0, 24))
        assert _sample_check(chart, rng, n=8) < 1e-8
    om = charts.overview.omega
    assert om.min() >= 0.75 and om.max() <= 4.6 and np.all(np.diff(om) > 0)
    assert np.isin(np.linspace(0.75, 4.6, 24), om).all()          # the uniform columns are kept
    assert om.size > 24                                            # plus columns across the tongues


@pytest.mark.parametrize("order, window", [(1, "principal_window"), (2, "second_window")])
def test_paper_chart_zoom_windows_frame_their_tongue(order, window):
    # at the smallest mass ratio the window's ends are stable and its middle is not (checked by
    # integration), and the tongue sits near Omega = 4/n
    charts = paper_chart(0.2, n=8, orders=(1, 2), curve_points=3)
    lo, hi = getattr(charts, window)
    assert lo < 4.0 / order < hi and hi - lo < 2.0 / order
    assert floquet_roll(lo, 0.0, 0.2).stable and floquet_roll(hi, 0.0, 0.2).stable
    edges = charts.edges[order]
    assert not floquet_roll(0.5 * (edges[0][0] + edges[1][0]), 0.0, 0.2).stable


def test_paper_chart_speaks_json():
    import json

    charts = paper_chart(0.01, n=4, orders=(1, 2), curve_points=2)
    d = charts.as_dict(series=False)
    assert d["amplitude_ratio"] == 0.01 and d["omega_range"] == [0.75, 4.6]
    assert "edges" not in d and d["principal"]["points"] == 16
    json.dumps(charts.as_dict(), allow_nan=False)


@pytest.mark.parametrize("kwargs, match", [(dict(omega_range=(4.0, 1.0)), "omega_range"),
                                           (dict(omega_range=4.0), "omega_range"),
                                           (dict(mass_ratio_range=(-1.0, 2.0)), "mass_ratio_range"),
                                           (dict(n=1), "n"), (dict(variant="eq99"), "variant")])
def test_bad_paper_chart_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        paper_chart(0.01, **kwargs)
