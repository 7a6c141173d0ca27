"""The free lumped-mass tether (stsbook.tether.chain*) against independent references.

References, none of them the chain code under test:
* the continuum modes of stsbook.tether.mode_frequencies (Galerkin, itself tested against Legendre and
  hypergeometric solutions) and the closed forms sqrt(3), sqrt(18), 2, sqrt(19) at ms = 0, and the
  heavy-subsatellite string asymptotics;
* the rigid-body Newton-Euler model stsbook.model.dynamics (a sympy derivation, Euler angles),
  at large pitch and roll;
* an elastic spring chain (a different formulation of the same tether) as EA grows;
* conservation of the Jacobi integral;
* linear theory: the chain's own normal modes, F'' + 3F = 0, and the forced response to shaking.
"""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from stsbook.tether import chain as ch
from stsbook.tether.chain_elastic import spring_rhs
from stsbook.tether.chain_modes import chain_matrices, chain_modes, convergence_order
from stsbook.tether.chain_initial import displacement, forced_response, mean_square_scale, place_chain
from stsbook.tether.chain_integration import run_chain
from stsbook.tether.chain_observables import angular_momentum, fit_growth, jacobi_integral
from stsbook.tether.mode_frequencies import heavy_frequencies, massless_frequencies, natural_frequencies

BEADS = (10, 20, 40, 80)


# ----------------------------------------------------------------------------- linear modes
@pytest.mark.parametrize("plane", ["in_plane", "out_of_plane"])
def test_massless_chain_converges_to_legendre_closed_forms_at_second_order(plane):
    exact = massless_frequencies(4, plane)          # sqrt3, sqrt18, ... / 2, sqrt19, ...
    errs = np.array([chain_modes(0.0, beads=n, count=4, plane=plane).omega / exact - 1.0 for n in BEADS])
    assert np.all(np.abs(errs[:, 0]) < 1e-12)       # rigid mode exact at every N
    for k in (1, 2, 3):
        p = convergence_order(BEADS[1:], errs[1:, k])    # asymptotic range N >= 20
        assert 1.85 < p < 2.15, (k, p)
    assert abs(errs[-1, 1]) < 5e-4


@pytest.mark.parametrize("mu", [0.01, 0.5, 2.0])
def test_chain_converges_to_continuum_modes(mu):
    for plane in ("in_plane", "out_of_plane"):
        ref = natural_frequencies(mu, count=4, plane=plane)
        errs = np.array([chain_modes(mu, beads=n, count=4, plane=plane).omega / ref - 1.0 for n in BEADS])
        assert convergence_order(BEADS, errs[:, 1]) == pytest.approx(2.0, abs=0.15)
        # Richardson: two resolutions extrapolate to the continuum far better than either
        rich = (4.0 * errs[-1, 1:] - errs[-2, 1:]) / 3.0
        assert np.all(np.abs(rich) < 0.05 * np.abs(errs[-1, 1:]))


def test_heavy_subsatellite_string_limit():
    mu = 1e3
    om = chain_modes(mu, beads=160, count=3).omega
    ref = heavy_frequencies(mu, count=3)
    assert om[0] == pytest.approx(math.sqrt(3.0), rel=1e-8)
    np.testing.assert_allclose(om[1:], ref[1:], rtol=2e-4)


def test_rigid_mode_and_first_moment_identity():
    """s^T K = 3 s^T M exactly (so F'' + 3F = 0 and the flexible modes are M-orthogonal to s)."""
    for mu in (0.0, 0.01, 2.0):
        c = ch.make_chain(mu, beads=17)
        m, d, e = chain_matrices(c)
        K = np.diag(d) + np.diag(e, 1) + np.diag(e, -1)
        np.testing.assert_allclose(c.s @ K, 3.0 * c.s * m, atol=1e-12)
        modes = chain_modes(c, count=5)
        np.testing.assert_allclose(modes.shapes.T @ (m[:, None] * modes.shapes), np.eye(5), atol=1e-10)
        assert np.max(np.abs((c.s * m) @ modes.shapes[:, 1:])) < 1e-10


def test_lumping_keeps_eq17_tension_and_mass():
    for mu in (0.0, 0.3, 2.0):
        c = ch.make_chain(mu, beads=9)
        assert c.equilibrium_tension()[0] == pytest.approx(3.0 * (mu + 0.5), rel=1e-14)
        assert c.total_mass == pytest.approx(mu + 1.0 - 0.5 / 9)


# ----------------------------------------------------------------------------- rigid limit
def _integrate(c, y0, orbits, rhs=None, n=201, rtol=1e-11):
    tau = np.linspace(0.0, 2 * np.pi * orbits, n)
    sol = solve_ivp(rhs or ch.constraint_rhs(c), (0, tau[-1]), y0, method="DOP853", t_eval=tau,
                    rtol=rtol, atol=1e-12)
    N = c.beads
    return tau, sol.y[:3 * N].T.reshape(-1, N, 3), sol.y[3 * N:6 * N].T.reshape(-1, N, 3)


def test_straight_chain_is_the_rigid_body_of_the_newton_euler_model():
    from stsbook.model.dynamics import simulate
    from stsbook.tether.chain_observables import direction_angles

    c = ch.make_chain(0.5, beads=8)
    th0, ph0 = 0.4, 0.3                                   # large angles: nonlinear coupling
    r0, _ = place_chain(c, np.zeros(8), roll0=ph0, pitch0=th0)
    y0 = np.concatenate((r0.ravel(), np.zeros(24), [c.link, 0.0]))
    tau, r, v = _integrate(c, y0, 2.0)
    ph, th = direction_angles(r[:, -1])
    ref = simulate(mass_ratio=0.5, amplitude_ratio=0.0, omega=1.0, phi0=ph0, theta0=th0, orbits=2,
                   length="constant", samples_per_orbit=100)
    assert np.max(np.abs(th - ref.theta)) < 1e-8
    assert np.max(np.abs(ph - ref.phi)) < 1e-8


@pytest.mark.parametrize("plane,expected", [("in_plane", math.sqrt(3.0)), ("out_of_plane", 2.0)])
def test_small_rigid_libration_frequencies(plane, expected):
    kw = dict(pitch0=0.0, roll0=1e-4) if plane == "out_of_plane" else dict()
    c = ch.make_chain(0.1, beads=6)
    r0, _ = place_chain(c, 1e-4 * c.s if plane == "in_plane" else np.zeros(6), **kw)
    y0 = np.concatenate((r0.ravel(), np.zeros(18), [c.link, 0.0]))
    tau, r, v = _integrate(c, y0, 3.0, n=3001)
    sig = -r[:, -1, 1] if plane == "in_plane" else r[:, -1, 2]
    # frequency from the zero crossings
    z = np.flatnonzero(np.sign(sig[1:]) != np.sign(sig[:-1]))
    t0 = tau[z] - sig[z] * (tau[z + 1] - tau[z]) / (sig[z + 1] - sig[z])
    omega = np.pi / np.mean(np.diff(t0))
    assert omega == pytest.approx(expected, rel=1e-5)


# ----------------------------------------------------------------------------- conservation
@pytest.mark.slow
def test_jacobi_conserved_over_20_orbits():
    run = run_chain(0.01, 0.02, beads=12, orbits=20, shape="mode", roll0=math.radians(2.0),
                    samples_per_orbit=20, rtol=1e-10, atol=1e-12)
    assert run.completed
    assert run.jacobi_rel_drift < 1e-8
    assert run.constraint_error < 1e-9


def test_angular_momentum_and_jacobi_of_the_equilibrium():
    """At rest along the vertical the chain turns with the frame: H = I wc z, J = -(3/2) I."""
    c = ch.make_chain(0.3, beads=7)
    r, _ = place_chain(c, np.zeros(7))
    v = np.zeros_like(r)
    inertia = float(np.sum(c.masses * c.s ** 2))
    np.testing.assert_allclose(angular_momentum(c, r, v), [0.0, 0.0, inertia], atol=1e-15)
    assert jacobi_integral(c, r, v) == pytest.approx(-1.5 * inertia, rel=1e-14)


# ----------------------------------------------------------------------------- an independent formulation
def test_spring_chain_converges_to_the_inextensible_chain_as_ea_grows():
    c = ch.make_chain(0.2, beads=6)
    w = displacement(c, 0.02, shape="mode", mode=2)
    r0, _ = place_chain(c, w, roll0=0.05)
    y0 = np.concatenate((r0.ravel(), np.zeros(18), [c.link, 0.0]))
    T = 0.25 * np.pi
    tau, r, _ = _integrate(c, y0, T / (2 * np.pi), n=2)
    diffs = []
    for k in (1e2, 1e3):
        ea = k * c.equilibrium_tension()[0]
        _, rs, _ = _integrate(c, y0, T / (2 * np.pi), rhs=spring_rhs(c, ea), n=2, rtol=1e-11)
        diffs.append(np.max(np.abs(rs[-1] - r[-1])))
    ratio = diffs[0] / diffs[1]
    assert 7.0 < ratio < 14.0                  # the difference falls like 1/EA


# ----------------------------------------------------------------------------- initial conditions
def test_shapes_have_exact_link_lengths_and_amplitude_mapping():
    c = ch.make_chain(0.01, beads=20)
    sine = displacement(c, 0.1, shape="sine")
    assert sine[9] == pytest.approx(0.1)                           # mid-length amplitude A0
    assert mean_square_scale(c, sine, 0.1) == pytest.approx(1.0)   # the map returns A0 for the sine
    w = displacement(c, 0.05, shape="mode", mode=2)
    assert np.sum(c.masses * w ** 2) == pytest.approx(np.sum(c.masses * sine ** 2) / 4)
    r, info = place_chain(c, w)
    d = np.diff(np.vstack((np.zeros(3), r)), axis=0)
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), c.link, rtol=1e-14)
    assert 0.5 < info.max_slope < 1.0                              # the light end swings steeply
    flex = displacement(c, 0.1, shape="sine-flexible")
    pitch = displacement(c, 0.1, shape="sine-pitch")
    np.testing.assert_allclose(flex + pitch, sine, atol=1e-15)
    assert abs(np.sum(c.masses * c.s * flex)) < 1e-15
    with pytest.raises(ValueError, match="slope"):
        place_chain(c, displacement(c, 0.2, shape="mode", mode=2))           # the paper's failure amplitude


def test_small_mode_oscillates_at_its_own_frequency_with_second_order_error():
    errs = []
    for a in (1e-3, 4e-3):
        run = run_chain(0.01, a, beads=10, orbits=1.0, shape="mode", roll0=0.0, samples_per_orbit=100)
        m2 = run.modal_in[:, 1]
        errs.append(np.max(np.abs(m2 - m2[0] * np.cos(run.natural_omega * run.tau))) / abs(m2[0]))
        assert np.max(np.abs(run.roll)) == 0.0              # roll is an invariant plane
    assert errs[0] < 2e-3
    assert errs[1] / errs[0] == pytest.approx(16.0, rel=0.25)   # the relative error grows like a^2


def test_driven_response_matches_linear_forced_response():
    c = ch.make_chain(0.5, beads=10)
    W = forced_response(c, 4.0)
    run = run_chain(0.5, 0.002, beads=10, orbits=1.0, drive_omega=4.0, roll0=0.0, samples_per_orbit=60)
    Y = run.drive.amplitude
    w = -run.r[:, :, 1]
    pred = np.outer(np.sin(4.0 * run.tau), W * Y)
    assert np.max(np.abs(w - pred)) < 0.02 * np.max(np.abs(pred))
    assert np.sum(c.masses * (W * Y) ** 2) == pytest.approx(0.002 ** 2 * 0.5 * 1.0, rel=1e-12)


def test_reel_holds_the_length_under_ref4():
    run = run_chain(2.0, 0.01, beads=8, orbits=2.0, shape="mode", law="ref4")
    assert run.completed and np.max(np.abs(run.eps)) < 2e-3
    assert np.all(np.abs(run.top_tension / 7.5 - 1.0) < 0.01)      # 3 (mu + 1/2), Eq. 17


def test_fit_growth_recovers_an_exponential():
    tau = np.linspace(0, 20 * np.pi, 2001)
    phi = 1e-3 * np.exp(0.05 * tau / (2 * np.pi)) * np.cos(2 * tau)
    rate = np.gradient(phi, tau)
    assert fit_growth(tau, phi, rate) == pytest.approx(0.05, abs=2e-3)


@pytest.mark.parametrize("kw,word", [
    (dict(mass_ratio=-1.0, amplitude_ratio=0.01), "mass_ratio"),
    (dict(mass_ratio=1.0, amplitude_ratio=1.5), "amplitude"),
    (dict(mass_ratio=1.0, amplitude_ratio=0.01, beads=1), "beads"),
    (dict(mass_ratio=1.0, amplitude_ratio=0.01, shape="zigzag"), "shape"),
    (dict(mass_ratio=1.0, amplitude_ratio=0.01, law="magic"), "law"),
    (dict(mass_ratio=1.0, amplitude_ratio=0.01, orbits=-1), "orbits"),
    (dict(mass_ratio=1.0, amplitude_ratio=0.01, roll0=2.0), "roll0"),
    (dict(mass_ratio=1.0, amplitude_ratio=0.01, drive_omega=0.0), "drive_omega"),
    (dict(mass_ratio=0.01, amplitude_ratio=0.2), "slope"),
])
def test_bad_input_names_the_parameter(kw, word):
    with pytest.raises(ValueError) as e:
        run_chain(orbits=kw.pop("orbits", 0.1), **kw)
    assert word in str(e.value) and "\n" not in str(e.value)


def test_consistent_theory_sees_no_first_order_pumping_at_constant_length():
    """Mode orthogonality (F = 0) and the consistent pitch response (F'' + 3F = 0) leave B_eff = 0."""
    from stsbook.tether.chain_theory import consistent_growth

    for shape in ("mode", "sine"):
        g, B = consistent_growth(4.2, 0.01, 0.05, shape=shape, beads=20, law="constant")
        assert g == 0.0 and B < 1e-12
    g, B = consistent_growth(4.2, 0.01, 0.05, shape="mode", beads=20, law="ref4")
    assert B > 1e-3                                # the length channel pumps, through the momentum p


def _growth_by_direct_integration(omega, b_f):
    """e-folds per orbit of phi'' + [4 - B_F Omega cos(Omega tau)] phi = 0: monodromy by solve_ivp."""
    period = 2 * math.pi / omega

    def rhs(t, y):
        k = 4.0 - b_f * omega * math.cos(omega * t)
        return [y[1], -k * y[0], y[3], -k * y[2]]

    y = solve_ivp(rhs, (0.0, period), [1.0, 0.0, 0.0, 1.0], method="DOP853", rtol=1e-12, atol=1e-14).y[:, -1]
    mult = np.max(np.abs(np.linalg.eigvals([[y[0], y[2]], [y[1], y[3]]])))
    return 2 * math.pi * math.log(mult) / period


@pytest.mark.parametrize("omega,mu,excess", [(4.0, 0.01, 0.5), (4.0, 2.0, 1.6), (2.0, 0.01, 3.0), (4.0, 0.01, 1.3)])
def test_first_moment_floquet_has_no_amplitude_cap(omega, mu, excess):
    """A B_F beyond 6/(pi(3mu + 1)) (no paper's wave A0/lc < 1 has such a B0) is evaluated as it
    stands (it used to get the growth of the capped B0); ``excess`` is B_F over that bound (0.5: a
    case below it)."""
    from stsbook.tether.chain_theory import first_moment_floquet

    inertia = mu + 1.0 / 3.0
    b_f = excess * 6.0 / (math.pi * (3.0 * mu + 1.0))
    got = first_moment_floquet(omega, first_moment_amplitude=0.5 * b_f * inertia, inertia=inertia)
    want = _growth_by_direct_integration(omega, b_f)
    assert want > 0
    assert got == pytest.approx(want, rel=1e-7)
