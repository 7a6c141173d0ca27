"""Transverse tether modes (stsbook.tether.transverse_galerkin, stsbook.tether.mode_frequencies) against closed forms and an independent exact solution.

References used here, none of them the Galerkin code under test:
* the rigid libration frequencies sqrt(3) and 2 (Eqs. 18-19 with epsilon = 0);
* the massless limit: odd Legendre polynomials (scipy.special.eval_legendre), Omega^2 = (3/2) n (n+1);
* the heavy limit: the fixed-fixed string n pi sqrt(3 mu) with its first correction;
* any mass ratio: the odd Legendre-function solution Y = s 2F1(a, b; 3/2; s^2/c^2) and the end
  condition lambda Y(1) = 3 Y'(1), solved with scipy.special.hyp2f1 (bracketing) and mpmath (roots);
* Mathieu characteristic values from scipy.special.mathieu_b for the tongue crossings.
"""
import functools
import math

import mpmath as mp
import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import eval_legendre, hyp2f1, mathieu_a, mathieu_b

from stsbook.tether import mode_frequencies, transverse_galerkin
from stsbook.tether import mode_tongues
from stsbook.tether.mode_tongues import (critical_amplitude, critical_mass_ratio, mode_vs_tongue,
                                         tongue_crossings)
from stsbook.tether.mode_frequencies import heavy_frequencies, massless_frequencies, natural_frequencies, tether_modes
from stsbook.tether.transverse_galerkin import galerkin_frequencies, galerkin_matrices, tension
from stsbook.roll.tongues import tongue


# ----------------------------------------------------------------------------- exact reference
def _char_scipy(lam, mu):
    """lambda Y(1) - 3 Y'(1) for Y = s 2F1(a, b; 3/2; s^2/c^2) (vectorised over lam)."""
    lam = np.asarray(lam, dtype=float)
    c2 = 1.0 + 2.0 * mu
    a = 0.75 + np.sqrt(1.0 / 16.0 + lam / 6.0)
    b = 1.5 - a
    z = 1.0 / c2
    F = hyp2f1(a, b, 1.5, z)
    dF = a * b / 1.5 * hyp2f1(a + 1, b + 1, 2.5, z)
    c = math.sqrt(c2)
    return lam * F / c - 3.0 * (F / c + 2.0 * z / c * dF)


def _char_mp(lam, mu):
    lam, mu = mp.mpf(lam), mp.mpf(mu)
    c2 = 1 + 2 * mu
    a = mp.mpf(3) / 4 + mp.sqrt(mp.mpf(1) / 16 + lam / 6)
    b = mp.mpf(3) / 2 - a
    z = 1 / c2
    F = mp.hyp2f1(a, b, 1.5, z)
    dF = a * b / mp.mpf(1.5) * mp.hyp2f1(a + 1, b + 1, 2.5, z)
    c = mp.sqrt(c2)
    return lam * F / c - 3 * (F / c + 2 * z / c * dF)


@functools.lru_cache(maxsize=None)
def exact_lambdas(mu, count):
    """First ``count`` eigenvalues lambda of the Sturm-Liouville problem, independently."""
    # lambda_k < 3 (mu + 1) (k pi)^2 (string bound); neighbouring lambda_k differ by > 20 %,
    # so a 0.5 % geometric grid misses no root
    grid = np.geomspace(0.5, 3.0 * (mu + 1.0) * (count * np.pi) ** 2, 1500)
    with np.errstate(over="ignore", invalid="ignore"):
        f = _char_scipy(grid, mu)
    for i in np.nonzero(~np.isfinite(f))[0]:  # scipy's hyp2f1 gives up at some points near z = 1
        f[i] = float(_char_mp(grid[i], mu))
    idx = np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)[0][:count]
    assert idx.size == count
    out = []
    with mp.workdps(25):
        for i in idx:
            root = mp.findroot(lambda x: _char_mp(x, mu), (mp.mpf(grid[i]), mp.mpf(grid[i + 1])),
                               solver="anderson")
            out.append(float(root))
    return np.array(out)


# ----------------------------------------------------------------------------- tension
@pytest.mark.parametrize("mu", [0.0, 0.01, 2.0])
def test_tension_matches_eq17_equilibrium_and_end_mass(mu):
    # Eq. 17 at rest: T_x / (l omega_c^2 (ms + mt)) = 3 m1*, m1* = (ms + mt/2)/(ms + mt)
    m1 = (mu + 0.5) / (mu + 1.0)
    assert tension(0.0, mu) == pytest.approx(3.0 * m1 * (mu + 1.0), rel=1e-15)
    # at the subsatellite the tether holds only the end mass: 3 omega_c^2 ms l
    assert tension(1.0, mu) == pytest.approx(3.0 * mu, abs=1e-15)
    # dT/dx = -3 omega_c^2 rho x: numerical derivative
    s, h = 0.37, 1e-6
    slope = (tension(s + h, mu) - tension(s - h, mu)) / (2 * h)
    assert slope == pytest.approx(-3.0 * s, rel=1e-8)


# ----------------------------------------------------------------------------- rigid modes
@pytest.mark.parametrize("mu", [0.0, 1e-3, 0.01, 0.5, 2.0, 100.0])
def test_rigid_modes_are_pitch_and_roll_librations(mu):
    w_in = tether_modes(mu, count=3, plane="in_plane")
    w_out = tether_modes(mu, count=3, plane="out_of_plane")
    assert w_in.omega[0] == pytest.approx(math.sqrt(3.0), rel=1e-12)   # theta'' + 3 theta = 0
    assert w_out.omega[0] == pytest.approx(2.0, rel=1e-12)             # phi'' + 4 phi = 0
    s = np.linspace(0, 1, 11)
    np.testing.assert_allclose(w_in.shape(s)[0], s, atol=1e-10)         # a straight line
    np.testing.assert_allclose(w_out.shape(s)[0], s, atol=1e-10)


# ----------------------------------------------------------------------------- limits
def test_massless_limit_is_legendre():
    # mu = 0: [(1 - s^2) Y']' + n(n+1) Y = 0 with Y(0) = 0 -> odd n, Omega^2 = 3 n (n+1) / 2
    n = np.array([1, 3, 5, 7, 9])
    expected = np.sqrt(1.5 * n * (n + 1))
    m = tether_modes(0.0, count=5)
    np.testing.assert_allclose(m.omega, expected, rtol=1e-12)
    np.testing.assert_allclose(massless_frequencies(5), expected, rtol=1e-15)
    np.testing.assert_allclose(tether_modes(0.0, count=5, plane="out_of_plane").omega,
                               np.sqrt(expected ** 2 + 1), rtol=1e-12)
    s = np.linspace(0, 1, 41)
    for k, nk in enumerate(n):
        P = eval_legendre(nk, s)
        P = P / np.max(np.abs(P)) * np.sign(P[1] - P[0])
        np.testing.assert_allclose(m.shape(s)[k], P, atol=1e-8)


@pytest.mark.parametrize("mu", [1e3, 1e4])
def test_heavy_limit_is_fixed_fixed_string(mu):
    m = tether_modes(mu, count=5)
    n = np.arange(1, 5)
    # leading order: uniform tension 3 omega_c^2 ms l, both ends fixed
    np.testing.assert_allclose(m.omega[1:] / (n * np.pi * math.sqrt(3 * mu)), 1.0, atol=2e-3 * 1e3 / mu)
    # first correction (tension profile and orthogonality to the rigid mode): error O(1/mu)
    lam_asym = 3 * mu * (n * np.pi) ** 2 + (n * np.pi) ** 2 + 21 / 4
    assert np.all(np.abs(m.omega[1:] ** 2 - lam_asym) < 10.0 / mu)
    assert np.all(np.abs(m.omega[1:] ** 2 - lam_asym + 21 / 4) > 5.0)  # the constant term matters
    np.testing.assert_allclose(heavy_frequencies(mu, count=5)[1:] ** 2, lam_asym, rtol=1e-15)


def test_eigenfunctions_have_k_minus_1_nodes():
    # Sturm oscillation theorem: mode k has k - 1 interior zeros
    s = np.linspace(1e-6, 1 - 1e-9, 20001)
    for mu in (0.0, 0.01, 2.0):
        Y = tether_modes(mu, count=6).shape(s)
        zeros = [int(np.sum(np.sign(y[:-1]) * np.sign(y[1:]) < 0)) for y in Y]
        assert zeros == [0, 1, 2, 3, 4, 5]


# ----------------------------------------------------------------------------- exact, any mu
@pytest.mark.parametrize("mu", [1e-3, 0.01, 0.3, 2.0, 50.0])
def test_against_legendre_function_solution(mu):
    lam = exact_lambdas(mu, 6)
    assert lam[0] == pytest.approx(3.0, rel=1e-12)
    np.testing.assert_allclose(tether_modes(mu, count=6, plane="in_plane").omega, np.sqrt(lam), rtol=1e-11)
    # out of plane the same problem holds for lambda = Omega^2 - 1
    np.testing.assert_allclose(tether_modes(mu, count=6, plane="out_of_plane").omega, np.sqrt(lam + 1), rtol=1e-11)


def test_spectral_convergence_and_reported_change():
    mu = 0.01
    lam = exact_lambdas(mu, 4)
    errs = []
    for n in (8, 16, 32, 64):
        K, M = galerkin_matrices(mu, n_basis=n)
        ev = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)[:4]
        errs.append(np.max(np.abs(ev / lam - 1)))
        # the library's fixed-basis solve (inverse problem with eigh) agrees
        np.testing.assert_allclose(galerkin_frequencies(mu, n_basis=n, count=4) ** 2, ev, rtol=1e-9)
    assert errs[0] > errs[1] > errs[2] > errs[3]
    assert errs[0] > 1e-6 and errs[3] < 1e-10
    big = galerkin_frequencies(2.0, n_basis=256, count=4)   # no loss of accuracy on a large basis
    np.testing.assert_allclose(big, np.sqrt(exact_lambdas(2.0, 4)), rtol=1e-12)
    m = tether_modes(mu, count=4, tol=1e-8)
    assert m.change < 1e-8
    np.testing.assert_allclose(m.omega, np.sqrt(lam), rtol=1e-10)


def test_first_order_mass_sensitivity_vanishes_at_zero():
    # d lambda / d mu at mu = 0 is 3 int Y'^2 - lambda Y(1)^2 = 3 n(n+1)/2 - 3 n(n+1)/2 = 0 for
    # Y = P_n (derived), so (lambda(mu) - lambda(0)) / mu falls tenfold per decade of mu, not O(1)
    r = [(natural_frequencies(mu, count=4)[1:] ** 2 - massless_frequencies(4)[1:] ** 2) / mu
         for mu in (1e-3, 1e-4)]
    ratio = r[1] / r[0]
    assert np.all((ratio > 0.08) & (ratio < 0.12))


def test_vectorised_frequencies_and_monotonic_in_mass_ratio():
    mus = np.linspace(0, 3, 31)
    f = natural_frequencies(mus, count=4)
    assert f.shape == (31, 4)
    assert np.all(np.diff(f[:, 1:], axis=0) > 0)          # flexible modes stiffen with ms
    np.testing.assert_allclose(f[:, 0], math.sqrt(3), rtol=1e-12)
    f2 = natural_frequencies(np.array([[0.0, 2.0]]), count=2)
    assert f2.shape == (1, 2, 2)


# ----------------------------------------------------------------------------- roll tongues
def test_no_mode_in_a_tongue_at_paper_amplitude():
    for mu in (0.0, 1e-3, 0.01, 0.1, 1.0, 2.0, 10.0):
        assert tongue_crossings(mu, 0.01, count=6) == ()
        assert tongue_crossings(mu, 0.01, count=6, plane="out_of_plane") == ()
        h = mode_vs_tongue(mu, 0.01, mode=2)
        assert h.order == 1 and not h.inside and h.omega > h.omega_high


def test_critical_amplitude_massless_against_scipy_mathieu():
    # mu = 0: Omega_2 = sqrt(18) exactly; B0 = 6A/pi, q = 2 B0 / Omega; the mode enters tongue 1
    # through its upper edge b_1(q) = 16/Omega^2 = 8/9
    q_star = brentq(lambda q: mathieu_b(1, q) - 8.0 / 9.0, 1e-6, 1.0, xtol=1e-14)
    a_star = q_star * math.pi * math.sqrt(18.0) / 12.0
    assert critical_amplitude(0.0) == pytest.approx(a_star, rel=1e-9)
    # printed Eq. 23: q = 2 B0 / Omega^2
    assert critical_amplitude(0.0, variant="printed-eq23") == pytest.approx(
        q_star * math.pi * 18.0 / 12.0, rel=1e-9)
    # out of plane: Omega_2 = sqrt(19)
    q_out = brentq(lambda q: mathieu_b(1, q) - 16.0 / 19.0, 1e-6, 1.0, xtol=1e-14)
    assert critical_amplitude(0.0, plane="out_of_plane") == pytest.approx(
        q_out * math.pi * math.sqrt(19.0) / 12.0, rel=1e-9)


def test_critical_amplitude_flips_exact_tongue_membership():
    for mu in (0.0, 0.01, 0.1):
        a = critical_amplitude(mu)
        assert 0.1 < a < 0.3
        assert not mode_vs_tongue(mu, a * (1 - 1e-7)).inside
        assert mode_vs_tongue(mu, a * (1 + 1e-7)).inside
    assert critical_amplitude(2.0) == math.inf       # the fully deployed case never resonates
    assert critical_amplitude(0.0, mode=3) == math.inf


def test_rigid_mode_needs_an_absurd_amplitude():
    # Omega = sqrt(3) sits between the tongues at 2 and 4/3; tongue 2 reaches it only near A0/lc = 1
    a = critical_amplitude(0.0, mode=1)
    assert 0.9 < a < 1.0
    om = math.sqrt(3)
    q = 2 * (6 * a / math.pi) / om
    assert mathieu_a(2, q) == pytest.approx(16 / 3, rel=1e-8)   # enters through the a_2 edge


def test_critical_mass_ratio_brackets_the_failure_case():
    assert critical_mass_ratio(0.01) is None
    m = critical_mass_ratio(0.2)
    assert 0.01 < m < 0.2
    assert mode_vs_tongue(m * (1 - 1e-6), 0.2).inside
    assert not mode_vs_tongue(m * (1 + 1e-6), 0.2).inside
    # the upper tongue edge falls with mu (B0 ~ 1/(3 mu + 1)), the mode rises
    edges = [tongue(1, mu, 0.2).omega_high for mu in (0.0, 0.05, 0.1)]
    assert edges[0] > edges[1] > edges[2]


# ----------------------------------------------------------------------------- validation
@pytest.mark.parametrize("call, word", [
    (lambda: tether_modes(-1.0), "mass_ratio"),
    (lambda: tether_modes(float("nan")), "mass_ratio"),
    (lambda: tether_modes(2e6), "mass_ratio"),
    (lambda: tether_modes(1.0, count=0), "count"),
    (lambda: tether_modes(1.0, count=51), "count"),
    (lambda: tether_modes(1.0, count=2.5), "count"),
    (lambda: tether_modes(1.0, plane="sideways"), "plane"),
    (lambda: tether_modes(1.0, tol=0.0), "tol"),
    (lambda: tether_modes(1.0, tol=1e-15), "tol"),
    (lambda: tension(1.5, 1.0), "s "),
    (lambda: critical_amplitude(1.0, variant="x"), "variant"),
    (lambda: mode_vs_tongue(1.0, 1.5), "amplitude"),
])
def test_bad_input_names_the_parameter(call, word):
    with pytest.raises(ValueError) as e:
        call()
    msg = str(e.value)
    assert word in msg and "\n" not in msg


def test_public_names_exist():
    for module in (transverse_galerkin, mode_frequencies, mode_tongues):
        for name in module.__all__:
            assert hasattr(module, name)


# ----------------------------------------------------------------------------- figures
def test_mode_figures_registered_and_render():
    from stsbook.figures import load_all
    from stsbook.figures import modes_figs as MF

    reg = load_all()
    for name in ("modes-frequency-curves", "tether-mode-shapes", "modes-on-fig2",
                 "modes-principal-tongue", "modes-critical-amplitude", "modes-on-inplane-chart"):
        assert name in reg
    figs = [MF.fig_modes_frequency_curves(n=9, count=3), MF.fig_tether_mode_shapes(count=2),
            MF.fig_modes_on_fig2(n=30, curve_points=7), MF.fig_modes_principal_tongue(amplitudes=(0.01, 0.2), n=7),
            MF.fig_modes_critical_amplitude(n=4)]
    for fig in figs:
        assert fig.axes
    # the principal-tongue figure marks the critical mass ratio at A0/lc = 0.2
    ax = figs[3].axes[0]
    dots = [ln for ln in ax.lines if ln.get_marker() == "o"]
    assert len(dots) == 1
    mu_star = critical_mass_ratio(0.2)
    assert dots[0].get_ydata()[0] == pytest.approx(mu_star)
    assert dots[0].get_xdata()[0] == pytest.approx(natural_frequencies(mu_star, count=2)[1])


# ----------------------------------------------------------------------------- modes on the Fig. 2 chart
def test_modes_on_chart_frequencies_and_charts_against_independent_routes():
    import json

    from stsbook.roll.floquet import floquet_roll
    from stsbook.tether.mode_chart import ModesOnChart, modes_on_chart

    r = modes_on_chart(0.2, n=12, orders=(1, 2), count=3, curve_points=4)
    assert isinstance(r, ModesOnChart)
    # mass ratio 0: odd Legendre polynomials, Omega^2 = 3 n (n + 1) / 2 for n = 1, 3, 5; out of
    # plane Omega_out^2 = Omega_in^2 + 1 everywhere
    assert r.mode_mass_ratios[0] == 0.0
    n = np.array([1, 3, 5])
    np.testing.assert_allclose(r.frequencies["in_plane"][0], np.sqrt(1.5 * n * (n + 1)), rtol=1e-8)
    for f in (r.frequencies, r.zoom_frequencies):
        np.testing.assert_allclose(f["out_of_plane"] ** 2, f["in_plane"] ** 2 + 1, rtol=1e-8)
    assert r.zoom_frequencies["in_plane"].shape == (4, 2)
    # chart cells against per-point half-period integration
    rng = np.random.default_rng(3)
    for chart in (r.chart, r.zoom_chart):
        for _ in range(6):
            i, j = rng.integers(chart.y.size), rng.integers(chart.omega.size)
            f = floquet_roll(chart.omega[j], chart.y[i], 0.2)
            assert f.stable == (not np.isfinite(chart.e_folding_orbits[i, j]))
    # inside the zoom's principal tongue, halfway between its edges, the roll grows
    lo, hi = r.zoom_edges[1]
    for k, mu in enumerate(r.zoom_edge_mass_ratios):
        assert lo[k] < hi[k]
        assert not floquet_roll(0.5 * (lo[k] + hi[k]), mu, 0.2).stable
    assert np.isin(np.linspace(3.8, 4.6, 12), r.zoom_chart.omega).all() and r.chart.omega.max() <= r.omega_range[1]
    d = r.as_dict(series=False)
    assert d["zoom"] == [3.8, 4.6, 0.0, 0.5] and "frequencies" not in d
    json.dumps(r.as_dict(), allow_nan=False)


@pytest.mark.parametrize("kwargs, match", [(dict(zoom=(4.6, 3.8, 0.0, 0.5)), "zoom"),
                                           (dict(zoom=(3.8, 4.6)), "zoom"),
                                           (dict(omega_range=(1.0, 1.0)), "omega_range"),
                                           (dict(mass_ratio_range=(0.0, -1.0)), "mass_ratio_range"),
                                           (dict(count=0), "count"), (dict(n=1), "n")])
def test_modes_on_chart_bad_input(kwargs, match):
    from stsbook.tether.mode_chart import modes_on_chart

    with pytest.raises(ValueError, match=match):
        modes_on_chart(0.01, **kwargs)
