"""State-dependent drag: loads, linearisation, equilibrium tilt, dissipation (issue 13)."""
import math

import numpy as np
import pytest

from stsbook.environment import density as D
from stsbook.environment.drag import PAPER_DRAG
from stsbook.environment.drag_loads import drag_loads, load_scales, state_vector
from stsbook.environment.drag_simulation import simulate_rigid
from stsbook.environment.equilibrium import drag_equilibrium
from stsbook.environment.generalized_forces import generalized_forces, roll_forcing
from stsbook.environment.linear_drag import jacobian, linearised_drag

TAU = np.linspace(0.0, 2.0 * np.pi, 7)[:-1]


@pytest.mark.parametrize("pitch", [0.0, -0.3])
def test_loads_at_rest_equal_the_nominal_generalized_forces(pitch):
    # a different code path (nodes, velocities and moments written afresh) for the straight line at rest
    g = generalized_forces(TAU, PAPER_DRAG, pitch=pitch, nodes=40)
    d = drag_loads(4.0, 2.0, 0.0, TAU, state_vector(theta=pitch), nodes=40)
    for a, b in ((d.roll_torque, g.roll_torque), (d.pitch_torque, g.pitch_torque), (d.axial_force, g.axial_force)):
        assert np.allclose(a, b, rtol=1e-12, atol=1e-12 * np.max(np.abs(g.pitch_torque)))


@pytest.mark.parametrize("mass_ratio,tether", [(2.0, "straight"), (0.01, "straight"), (0.01, "deformed")])
def test_jacobian_matches_central_differences(mass_ratio, tether):
    eq = drag_equilibrium(mass_ratio, samples=8, quasistatic=False)
    tau, ys = eq.tau[:4], eq.states()[:4].copy()
    ys += np.array([0.01, 0.003, 0.0, 0.002, 0.02, 0.01])       # off the equilibrium, rates and roll on
    J = jacobian(4.0, mass_ratio, 0.2, tau, ys, tether=tether)
    h = 1e-6
    Jf = np.empty_like(J)
    for j in range(6):
        d = np.zeros(6)
        d[j] = h
        up = drag_loads(4.0, mass_ratio, 0.2, tau, ys + d, tether=tether, nodes=48).generalized
        dn = drag_loads(4.0, mass_ratio, 0.2, tau, ys - d, tether=tether, nodes=48).generalized
        Jf[:, :, j] = (up - dn) / (2 * h)
    scale = np.max(np.abs(J), axis=2, keepdims=True)               # per equation row
    assert np.max(np.abs(J - Jf) / scale) < 1e-6
    big = np.abs(J) > 1e-3 * scale
    assert np.max(np.abs(J - Jf)[big] / np.abs(J)[big]) < 1e-6


def test_roll_damping_closed_form_equatorial_orbit():
    # equatorial orbit, vertical line, fixed C_D: the wind is along-track only and a roll rate
    # moves each element straight across it, so q_phi/phi' = -(int rho Cd D |w| x^2 dx + sphere) / (I wc)
    m = PAPER_DRAG.with_(inclination_deg=0.0, cd_tether=2.2, cd_subsatellite=2.2)
    wc, l, Rs = m.orbital_rate, m.tether_length_m, m.shuttle_radius
    W = lambda x: (wc - 7.2921150e-5) * (Rs - x)
    # piecewise Gauss-Legendre between the 250-m knots of the density table (smooth on each piece)
    knots = np.unique(np.concatenate([[0.0, l], m.altitude_m - np.arange(0.0, 1e6, 250.0)]))
    knots = knots[(knots >= 0) & (knots <= l)]
    xg, wg = np.polynomial.legendre.leggauss(8)
    a_, b_ = knots[:-1, None], knots[1:, None]
    x = 0.5 * (b_ - a_) * xg + 0.5 * (a_ + b_)
    wx = 0.5 * (b_ - a_) * wg
    integrand = 0.5 * D.density(m.altitude_m - x) * 2.2 * m.tether_diameter_m * W(x) * x * x
    tether = float(np.sum(integrand * wx))
    sphere = 0.5 * float(D.density(m.altitude_m - l)) * 2.2 * math.pi / 4 * m.subsatellite_diameter_m ** 2 * W(l) * l * l
    expected = -(tether + sphere) * wc / load_scales(2.0, model=m)[2]
    J = jacobian(4.0, 2.0, 0.0, [0.0], np.zeros(6), model=m, nodes=96)
    assert abs(J[0, 2, 5] / expected - 1) < 1e-4


def test_dissipation_is_negative_in_the_wind_frame():
    rng = np.random.default_rng(1)
    for _ in range(5):
        y = rng.normal(size=6) * np.array([0.02, 0.01, 0.3, 0.05, 0.2, 0.05])
        d = drag_loads(4.0, 0.5, 0.1, TAU, y, tether="deformed")
        assert np.all(d.power < 0)
    # the rate part of the linearised drag dissipates: in SI, the damping matrix C = dQ/dq' of the
    # generalized forces (axial force, pitch and roll torques) conjugate to q = (l, theta, phi) is
    # symmetric (f = -K v with K symmetric, Q = J^T f) and negative semi-definite: dq'^T C dq' <= 0
    eq = drag_equilibrium(0.01, samples=8, quasistatic=False)
    J = jacobian(4.0, 0.01, 0.0, eq.tau, eq.states())
    m = PAPER_DRAG
    rate = np.array([m.tether_length_m * m.orbital_rate, m.orbital_rate, m.orbital_rate])
    for Jt in J:
        C = Jt[:, [1, 3, 5]] * load_scales(0.01)[:, None] / rate[None, :]
        assert np.allclose(C, C.T, rtol=1e-6, atol=1e-9 * np.abs(C).max())
        assert np.all(np.linalg.eigvalsh(0.5 * (C + C.T)) <= 1e-12 * np.abs(C).max())


def test_zero_density_no_tilt_no_drag_terms():
    m = PAPER_DRAG.with_(density_scale=0.0)
    ld = linearised_drag(0.01, model=m, samples=8)
    assert ld.equilibrium.theta_mean == 0.0 and np.all(ld.jacobian == 0.0)
    assert ld.roll_stiffness() == 4.0 and ld.roll_damping == 0.0


def test_weak_drag_tilt_is_the_linear_eq18_offset():
    # for a faint atmosphere the balance 3 sin(t) cos(t) = q(t) tends to Eq. 18's t = <C_y>/(3 I wc^2),
    # which stsbook.environment.generalized_forces.roll_forcing reports as pitch_offset
    m = PAPER_DRAG.with_(density_scale=1e-4)
    eq = drag_equilibrium(2.0, model=m, samples=64, nodes=96, quasistatic=False)
    ref = roll_forcing(m, mass_ratio=2.0, samples=64, nodes=96).pitch_offset
    assert abs(eq.theta_mean / ref - 1) < 1e-3


@pytest.mark.slow
@pytest.mark.parametrize("inclination,tol_deg", [(0.0, 1e-4), (90.0, 0.03)])
def test_tilt_agrees_with_a_nonlinear_run_that_settles(inclination, tol_deg):
    # light subsatellite (tilt ~26 deg); extra Rayleigh damping only speeds the settling. Equatorial:
    # no cross wind, the roll stays zero and the balance is exact. Polar: the cross wind's forced roll
    # (~2 deg) shifts the pitch balance at second order (cos^2 phi), ~0.01 deg.
    m = PAPER_DRAG.with_(inclination_deg=inclination)
    eq = drag_equilibrium(0.01, model=m, nodes=16, quasistatic=False)
    run = simulate_rigid(0.01, model=m, theta0=eq.theta_mean + math.radians(2.0), orbits=10, extra_damping=0.3,
                         nodes=16, rtol=1e-9, atol=1e-11)
    last = run.orbits >= 9
    assert abs(math.degrees(run.theta[last].mean()) - eq.tilt_deg) < tol_deg
    assert eq.tilt_deg < -20


@pytest.mark.slow
def test_roll_frequency_and_damping_agree_with_a_nonlinear_run():
    # free roll = run with a small initial roll minus the run without (same forced response)
    mu, N = 0.01, 16
    eq = drag_equilibrium(mu, nodes=N, quasistatic=False)
    ld = linearised_drag(mu, equilibrium=eq, nodes=N)
    kw = dict(theta0=eq.theta[0], theta_rate0=eq.theta_rate[0], orbits=4, nodes=N, samples_per_orbit=300,
              rtol=1e-9, atol=1e-12)
    ph = simulate_rigid(mu, phi0=math.radians(0.5), **kw)
    ph0 = simulate_rigid(mu, phi0=0.0, **kw)
    x = ph.phi - ph0.phi
    z = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    tz = ph.tau[z] - x[z] * (ph.tau[z + 1] - ph.tau[z]) / (x[z + 1] - x[z])
    freq = 2 * np.pi * (len(tz) - 1) / (tz[-1] - tz[0])
    assert abs(freq / math.sqrt(ld.roll_stiffness() - ld.roll_damping ** 2 / 4) - 1) < 2e-3
    assert abs(freq - eq.roll_frequency) > 0.1          # the gravity-gradient-only sqrt(1 + 3cos^2) is wrong
    peaks = [np.max(np.abs(x[(ph.orbits >= k) & (ph.orbits < k + 1)])) for k in range(4)]
    decay = -np.polyfit(2 * np.pi * np.arange(4), np.log(peaks), 1)[0]
    assert abs(decay / ld.roll_damping_per_radian - 1) < 0.1
