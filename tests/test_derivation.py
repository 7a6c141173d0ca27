"""Tests of the symbolic re-derivation (stsbook.model.derivation) and of the errata table (stsbook.model.errata).

References used here, none of them produced by the code under test:
* the paper's own Eq. 6 and the printed Eqs. 17-19 (typed in below from the paper);
* the engine's roll equation (stsbook.roll.equation), a separate implementation;
* an inertial-frame derivation and Lagrange's equations (different routes to the same equations);
* the straight-tether matrices of stsbook.inplane.control (written from the paper's Eqs. 17-18);
* classical facts: trace of the gravity-gradient tensor is 0, roll stiffness 4, pitch 3.
"""
import numpy as np
import pytest
import sympy as sp

from stsbook.inplane import control
from stsbook.model import derivation as dv
from stsbook.model.choices import Choices, CONSISTENT, PAPER
from stsbook.model.derivation_cache import CACHE_FILE, CACHED_CHOICES, cache_document, from_cache, write_cache
from stsbook.model.frames import angular_velocity, gravity_gradient_matrix, printed_eq4
from stsbook.model.lagrange import jacobi_integral, lagrange_point_mass, lagrange_rigid
from stsbook.model.linearization import consistent_roll_coefficient, linearize, roll_coefficient
from stsbook.model.symbols import S
from stsbook.model.trig import trig_equal
from stsbook.model import errata as er
from stsbook.model.printed import m2_star_printed, printed_linear
from stsbook import floquet
from stsbook.roll import equation as roll
from stsbook.roll.floquet import floquet_roll

c, s = sp.cos, sp.sin


def test_angular_velocity_is_eq6():
    eq6 = sp.Matrix([(S.th1 - S.wc) * s(S.ph), (S.th1 - S.wc) * c(S.ph), S.ph1])
    assert sp.simplify(angular_velocity() - eq6) == sp.zeros(3, 1)


def test_gravity_gradient_signs_against_printed_eq4():
    M, P = gravity_gradient_matrix(), printed_eq4()
    assert M == M.T
    assert sp.simplify(M.trace()) == 0                      # traceless tidal tensor
    for i in range(3):
        for j in range(3):
            same = sp.simplify(M[i, j] - P[i, j]) == 0
            flipped = sp.simplify(M[i, j] + P[i, j]) == 0
            if {i, j} in ({0, 1}, {1, 2}):
                assert flipped and not same, (i, j)
            else:
                assert same, (i, j)


def test_roll_stiffness_from_eq4():
    # derived M gives the classical roll libration stiffness 4; the printed Eq. 4 would give -2
    assert er.roll_stiffness() == 4
    assert er.roll_stiffness(printed_eq4()) == -2


def test_derived_linear_roll_is_symbolically_the_engine_equation():
    p = roll_coefficient(linearize())
    assert sp.simplify(p - consistent_roll_coefficient()) == 0
    # the same expression written from the brief / Eq. 19-21, independently of the module
    mu = S.ms / S.mt
    B0 = 6 * S.a / (sp.pi * (3 * mu + 1))
    assert sp.simplify(p - (4 - B0 * S.Omega * sp.sin(S.Omega * S.tau))) == 0


def test_derived_roll_coefficient_equals_engine_numerically():
    p = sp.lambdify((S.tau, S.Omega, S.a, S.ms, S.mt), roll_coefficient(), "numpy")
    rng = np.random.default_rng(4)
    for _ in range(20):
        om, mu, amp = rng.uniform(0.3, 6), rng.uniform(0, 3), rng.uniform(0, 0.5)
        tau = rng.uniform(0, 20, 7)
        want = roll.coefficient(tau, om, b0_value=roll.b0(mu, amp), variant="eq23-with-omega")
        np.testing.assert_allclose(p(tau, om, amp, mu, 1.0), want, rtol=1e-14, atol=1e-14)


def test_derived_roll_floquet_trace_equals_engine():
    p = sp.lambdify((S.tau, S.Omega, S.a, S.ms, S.mt), roll_coefficient(), "math")
    for om, mu, amp in ((4.0, 0.01, 0.2), (2.0, 2.0, 0.01), (3.3, 0.5, 0.1)):
        Z = floquet.monodromy(lambda t: np.array([[0.0, 1.0], [-p(t, om, amp, mu, 1.0), 0.0]]),
                              2 * np.pi / om, 2)
        assert np.trace(Z) == pytest.approx(floquet_roll(om, mu, amp).trace, abs=1e-9)


def test_roll_equation_does_not_depend_on_the_modelling_choices():
    base = roll_coefficient()
    for ch in CACHED_CHOICES[1:]:
        assert sp.simplify(roll_coefficient(linearize(dv.newton_euler(ch))) - base) == 0, ch


def test_mathieu_form_of_eq21():
    # xi = Omega tau/2 - pi/4 turns phi'' + p phi = 0 into d2phi/dxi2 + (a - 2 q cos 2 xi) phi = 0
    xi = sp.Symbol("xi")
    p = roll_coefficient().subs(S.tau, 2 * (xi + sp.pi / 4) / S.Omega)
    k = sp.simplify(p * 4 / S.Omega ** 2)
    mu, amp, om = 0.3, 0.07, 3.1
    a_m, q_m = roll.mathieu_parameters(om, mu, amp)
    vals = {S.ms: mu, S.mt: 1, S.a: amp, S.Omega: om}
    for x in (0.1, 0.7, 2.0):
        assert float(k.subs(vals).subs(xi, x)) == pytest.approx(a_m - 2 * q_m * np.cos(2 * x), rel=1e-13)


@pytest.mark.slow
def test_newton_euler_equals_inertial_frame_derivation():
    for ch in (PAPER, Choices(subsatellite="displaced", deployment="stretch")):
        ne = dv.newton_euler(ch, fresh=True)
        ie = dv.inertial_equations(ch)
        for a, b in zip(ne.as_tuple(), ie.as_tuple()):
            assert trig_equal(a, b)


def test_cache_writer_and_reader_are_inverse(tmp_path):
    """What from_cache parses, cache_document writes back to the committed text (srepr round trip)."""
    import json

    committed = json.loads(CACHE_FILE.read_text())["entries"]
    pairs = [from_cache(ch) for ch in CACHED_CHOICES]
    assert cache_document(pairs)["entries"] == committed
    out = write_cache(pairs, tmp_path / "cache.json")
    assert json.loads(out.read_text())["entries"] == committed
    assert from_cache(CONSISTENT) is not None       # the reader still reads the committed file


@pytest.mark.slow
def test_cache_matches_fresh_derivation():
    for ch in CACHED_CHOICES:
        cached = from_cache(ch)
        assert cached is not None, ch
        fresh = dv.newton_euler(ch, fresh=True)
        for a, b in zip(cached[0].as_tuple(), fresh.as_tuple()):
            assert sp.expand(a - b) == 0
        lin = linearize(fresh, fresh=True)
        for k in ("length", "pitch", "roll"):
            assert sp.simplify(getattr(cached[1], k) - getattr(lin, k)) == 0


def test_subsatellite_terms_agree_with_lagrange():
    eom = dv.newton_euler()
    parts = [sp.expand(e).coeff(S.ms) * S.ms for e in eom.as_tuple()]
    El, Eth, Eph = lagrange_point_mass()
    assert trig_equal(El, parts[0])
    assert trig_equal(Eth, c(S.ph) * parts[1])      # generalized force of theta: cos(phi) C_y
    assert trig_equal(Eph, parts[2])


def test_rigid_constant_length_equations_agree_with_lagrange():
    eom = dv.newton_euler()
    rigid = {S.l: S.lc, S.l1: 0, S.l2: 0, S.A0: 0}
    Eth, Eph = lagrange_rigid()
    assert trig_equal(Eth, c(S.ph) * eom.pitch.subs(rigid))
    assert trig_equal(Eph, eom.roll.subs(rigid))


def test_jacobi_integral_is_conserved_by_the_newton_euler_equations():
    eom = dv.newton_euler()
    rigid = {S.l: S.lc, S.l1: 0, S.l2: 0, S.A0: 0}
    pitch, rolleq = eom.pitch.subs(rigid), eom.roll.subs(rigid)
    sol = sp.solve([pitch, rolleq], [S.th2, S.ph2], dict=True)[0]
    h = jacobi_integral()
    hdot = sum(sp.diff(h, q0) * q1 + sp.diff(h, q1) * q2 for q0, q1, q2 in S.jet[1:])
    assert sp.simplify(hdot.subs(sol)) == 0


def test_linear_in_plane_rigid_part_matches_control_matrices():
    """At A0 = 0 the derived Eqs. 17-18 are x' = A x + B u of stsbook.inplane.control."""
    lin = linearize()
    for mu in (0.01, 0.5, 2.0):
        vals = {S.ms: mu, S.mt: 1, S.a: 0}
        L = sp.expand(lin.length.subs(vals))
        P = sp.expand(lin.pitch.subs(vals) / (mu + sp.Rational(1, 3)))
        A, B = control.rigid_matrices(mu)
        m1 = (mu + 0.5) / (mu + 1)
        # length: eps'' = u + A[1] x with u = T~ + 3 m1*; so L - (-3 m1*) - eps'' = -A[1].x
        x = (S.eps, S.eps1, S.lth, S.lth1)
        rowL = sp.expand(S.eps2 - (L + 3 * m1))
        rowP = sp.expand(S.lth2 - P)
        for j, v in enumerate(x):
            assert float(rowL.coeff(v)) == pytest.approx(A[1, j], abs=1e-13)
            assert float(rowP.coeff(v)) == pytest.approx(A[3, j], abs=1e-13)
        assert float(rowL.subs({v: 0 for v in x})) == pytest.approx(0, abs=1e-13)


def test_printed_linear_eq17_rigid_part_and_m1_agree():
    pr = printed_linear()["17"].subs(S.a, 0)
    de = linearize().length.subs(S.a, 0)
    assert sp.simplify(pr - de) == 0


def test_printed_roll_eq19_left_side_agrees():
    assert sp.simplify(printed_linear()["19"] - linearize().roll) == 0


def test_errata_table_is_complete():
    assert er.completeness() == {k: 0 for k in ("12", "15", "16", "17", "18", "19")}


def test_errata_rows_cover_the_issue_list():
    eqs = {r.equation for r in er.errata()}
    for needed in ("4", "5", "12", "13", "15", "16", "17", "18", "19", "23", "III, case 1", "III, case 4"):
        assert needed in eqs
    assert all(r.verdict in er.VERDICTS for r in er.errata())


def test_verdict_evidence_printed_nonlinear_vs_printed_linear():
    """Which printed nonlinear terms did the paper's own linear equations use?"""
    lp, pl = er.linearized_printed(), printed_linear()
    # Eq. 16 read literally leaves a phi' cos term that Eq. 19 does not have -> typo that cancels
    extra = sp.simplify(lp.roll - pl["19"])
    assert extra != 0 and extra.has(S.lph1) and not extra.has(S.lph)
    # Eq. 12 as printed gives a different rigid length equation than Eq. 17 prints -> typo
    d = sp.simplify((lp.length - pl["17"]).subs(S.a, 0))
    assert d != 0
    # Eq. 13's +M13 is what Eq. 17's (3 theta + theta'') came from -> the sign error propagated
    coef_print = sp.expand(lp.length).coeff(S.lth).coeff(sp.cos(S.Omega * S.tau))
    coef_derived = sp.expand(linearize().length).coeff(S.lth).coeff(sp.cos(S.Omega * S.tau))
    assert sp.simplify(coef_print + coef_derived) == 0 and coef_derived != 0


def test_m2_star_mismatch():
    assert sp.simplify(m2_star_printed() - er.m2_star_derived()) != 0
    # the printed m2* is the eps' coefficient of Eq. 18 divided by (ms + mt/3)
    P = sp.expand(linearize().pitch.subs(S.a, 0))
    assert sp.simplify(-P.coeff(S.eps1) / (S.ms + S.mt / 3) - m2_star_printed()) == 0


def test_bad_choice_raises():
    with pytest.raises(ValueError, match="elastic"):
        Choices(elastic="sometimes")


# ----------------------------------------------------------------------------- issue 11: the elastic choice
def test_default_is_the_consistent_model_and_old_names_still_work():
    assert Choices() == CONSISTENT and CONSISTENT.elastic == "consistent"
    assert PAPER.elastic == "paper"
    assert Choices(elastic="omitted") == CONSISTENT
    assert Choices(elastic="included") == PAPER
    assert dv.newton_euler().choices == CONSISTENT


def _pitch_forcing(choices):
    """cos(Omega tau) coefficient of the linear pitch equation with every state variable at 0."""
    P = sp.expand(linearize(dv.newton_euler(choices)).pitch)
    zero = {v: 0 for v in (S.eps, S.eps1, S.eps2, S.lth, S.lth1, S.lth2)}
    return sp.expand(P.subs(zero)).coeff(sp.cos(S.Omega * S.tau))


def test_h1_pitch_forcing_is_omega_squared_minus_3_when_internal_forces_cancel():
    # H1 of issue 11, typed from the issue: (Omega^2 - 3)/pi, against the paper's -3/pi (Eq. 18)
    assert sp.simplify(_pitch_forcing(CONSISTENT) - S.a * S.mt * (S.Omega ** 2 - 3) / sp.pi) == 0
    assert sp.simplify(_pitch_forcing(PAPER) - (-3 * S.a * S.mt / sp.pi)) == 0


def test_string_force_and_its_end_reaction_have_no_net_moment():
    tether, end = dv.string_moments()
    assert tether != 0 and sp.simplify(tether + end) == 0
    # the paper's pitch equation is the consistent one minus exactly the tether's string moment
    at_lc = {S.l: S.lc, S.l1: 0, S.l2: 0}
    diff = (dv.newton_euler(PAPER).pitch - dv.newton_euler(CONSISTENT).pitch).subs(at_lc)
    assert sp.simplify(diff + tether) == 0


def test_consistent_pitch_is_the_first_moment_equation():
    r"""F'' + 3F = -(2 ms + mt) eps' with F = mt a cos/pi - (ms + mt/3) theta (paper: + Q'')."""
    tau = S.tau
    th = sp.Function("th")(tau)
    ep = sp.Function("ep")(tau)
    Q = S.mt * S.a * sp.cos(S.Omega * tau) / sp.pi          # int x q dm / lc^2, typed
    F = Q - (S.ms + S.mt / 3) * th
    first_moment_eq = sp.diff(F, tau, 2) + 3 * F + (2 * S.ms + S.mt) * sp.diff(ep, tau)
    to_jets = {sp.diff(th, tau, 2): S.lth2, sp.diff(th, tau): S.lth1, th: S.lth,
               sp.diff(ep, tau): S.eps1}
    lhs = sp.expand(first_moment_eq.subs(to_jets))
    for choices, extra in ((CONSISTENT, 0), (PAPER, sp.diff(Q, tau, 2))):
        P = sp.expand(linearize(dv.newton_euler(choices)).pitch)
        first_order = P.subs(S.a, 0) + sp.expand(P.diff(S.a).subs(
            {S.a: 0, S.eps: 0, S.eps1: 0, S.eps2: 0, S.lth: 0, S.lth1: 0, S.lth2: 0})) * S.a
        # the pitch equation (= 0, no torque) is -(F'' + 3F + (2ms+mt) eps') [+ Q'' for the paper]
        assert sp.simplify(first_order + lhs - extra) == 0, choices


def test_lagrange_with_the_wave_matches_the_consistent_model_only():
    from stsbook.model import lagrange

    typed_torque = S.mt * S.A0 * S.w ** 2 * S.lc / sp.pi * sp.cos(S.w * S.t) * sp.cos(S.ph)
    cons = lagrange.wave_residuals("consistent")
    assert cons.pitch == 0 and cons.roll == 0
    paper = lagrange.wave_residuals("paper")
    assert paper.roll == 0
    assert sp.simplify(paper.pitch - typed_torque) == 0
    assert sp.simplify(paper.elastic_torque - typed_torque) == 0
    # the wave terms are really in the check: the consistent pitch residual is zero only with them
    Eth, _ = lagrange.lagrange_wave()
    assert Eth.has(S.A0) and sp.expand(Eth).coeff(S.A0) != 0
