"""Hill's-method Mathieu functions against scipy, closed forms and direct integration."""
import numpy as np
import pytest
from scipy.special import mathieu_a, mathieu_b

from stsbook.roll.mathieu import CharacteristicCurves, characteristic_value, discriminant, ince_strutt_curves


@pytest.mark.parametrize("n", range(0, 7))
@pytest.mark.parametrize("q", [1e-4, 0.0027, 0.1, 1.0, 3.0])
def test_characteristic_values_match_scipy(n, q):
    assert characteristic_value(n, q, "a") == pytest.approx(mathieu_a(n, q), rel=1e-12, abs=1e-12)
    if n >= 1:
        assert characteristic_value(n, q, "b") == pytest.approx(mathieu_b(n, q), rel=1e-12, abs=1e-12)


def test_characteristic_values_small_q_series():
    # Abramowitz & Stegun 20.2.25 power series
    q = 0.01
    assert characteristic_value(1, q, "a") == pytest.approx(1 + q - q**2 / 8 - q**3 / 64, abs=1e-9)
    assert characteristic_value(1, q, "b") == pytest.approx(1 - q - q**2 / 8 + q**3 / 64, abs=1e-9)
    assert characteristic_value(2, q, "a") == pytest.approx(4 + 5 * q**2 / 12 - 763 * q**4 / 13824, abs=1e-13)
    assert characteristic_value(2, q, "b") == pytest.approx(4 - q**2 / 12 + 5 * q**4 / 13824, abs=1e-13)


@pytest.mark.parametrize("a", [0.0, 0.3, 1.0, 2.5, 4.0, 9.7, 64.0, 400.0])
def test_discriminant_constant_coefficient_closed_form(a):
    dm2, dp2 = discriminant(a, 0.0)
    exact = 2 * np.cos(np.pi * np.sqrt(a))
    assert float(dm2) + 2 == pytest.approx(exact, abs=1e-13)
    assert float(dp2) - 2 == pytest.approx(exact, abs=1e-13)
    # factored forms: -4 sin^2 and 4 cos^2 of pi sqrt(a)/2, to relative precision
    assert float(dm2) == pytest.approx(-4 * np.sin(np.pi * np.sqrt(a) / 2) ** 2, rel=1e-12, abs=1e-28)
    assert float(dp2) == pytest.approx(4 * np.cos(np.pi * np.sqrt(a) / 2) ** 2, rel=1e-11, abs=1e-28)


@pytest.mark.parametrize("a,q", [(1.3, 0.2), (4.0, 0.0027), (1.0, 0.01), (16.0, 3.0), (64.0, 7.6),
                                 (0.3, 0.5), (9.0, 1.0), (2.5, 4.0), (0.05, 4.0), (1600.0, 0.3)])
def test_discriminant_matches_direct_integration(a, q, mathieu_trace_direct):
    dm2, dp2 = discriminant(a, q)
    ref = mathieu_trace_direct(a, q)
    assert float(dm2) + 2 == pytest.approx(ref, abs=2e-10 * max(1, abs(ref)))
    assert float(dp2) - 2 == pytest.approx(ref, abs=2e-10 * max(1, abs(ref)))


def test_discriminant_zeros_are_characteristic_values():
    # On a tongue edge one factor vanishes: the edges are a_n(q), b_n(q) from scipy.
    q = 0.7
    for n, kind, f in [(1, "a", mathieu_a), (1, "b", mathieu_b), (3, "a", mathieu_a)]:
        dm2, dp2 = discriminant(f(n, q), q)
        assert abs(float(dp2)) < 1e-11
    for n, kind, f in [(2, "a", mathieu_a), (2, "b", mathieu_b), (4, "b", mathieu_b)]:
        dm2, dp2 = discriminant(f(n, q), q)
        assert abs(float(dm2)) < 1e-11


def test_discriminant_vectorised_matches_scalar():
    a = np.linspace(0.4, 30, 7)
    q = np.linspace(0, 2, 5)[:, None]
    dm2, dp2 = discriminant(a[None, :], q)
    for i in range(q.shape[0]):
        for j in range(a.size):
            s_dm2, s_dp2 = discriminant(a[j], float(q[i, 0]))
            assert float(dm2[i, j]) == pytest.approx(float(s_dm2), rel=1e-12, abs=1e-13)


def test_bad_arguments():
    with pytest.raises(ValueError, match="kind"):
        characteristic_value(1, 0.1, "c")
    with pytest.raises(ValueError, match="order"):
        characteristic_value(0, 0.1, "b")
    with pytest.raises(ValueError, match="which"):
        discriminant(1.0, 0.1, which="neither")


def test_ince_strutt_curves_match_scipy():
    """Every sample of the chart's edges is scipy's characteristic value (Cephes, not Hill's method)."""
    curves = ince_strutt_curves(3.0, orders=5, points=13)
    assert isinstance(curves, CharacteristicCurves) and curves.orders == 5
    q = np.linspace(0.0, 3.0, 13)
    np.testing.assert_array_equal(curves.q, q)
    assert curves.a.shape == curves.b.shape == (6, 13)
    for n in range(6):
        np.testing.assert_allclose(curves.a[n], mathieu_a(n, q), rtol=1e-12, atol=1e-12)
    assert np.isnan(curves.b[0]).all()                      # there is no b_0
    for n in range(1, 6):
        np.testing.assert_allclose(curves.b[n], mathieu_b(n, q), rtol=1e-12, atol=1e-12)


def test_ince_strutt_curves_start_at_n_squared_and_bound_the_tongues():
    # q = 0: a_n = b_n = n^2 (the free oscillator); q > 0: each tongue b_n < a_n is open, and the
    # small-q series a_1 = 1 + q - q^2/8, b_1 = 1 - q - q^2/8 (Abramowitz & Stegun 20.2.25)
    curves = ince_strutt_curves(0.06, orders=3, points=7)
    n = np.arange(4)
    np.testing.assert_allclose(curves.a[:, 0], n ** 2, atol=1e-13)
    np.testing.assert_allclose(curves.b[1:, 0], n[1:] ** 2, atol=1e-13)
    assert (curves.a[1:, 1:] > curves.b[1:, 1:]).all()
    q = curves.q
    np.testing.assert_allclose(curves.a[1], 1 + q - q ** 2 / 8 - q ** 3 / 64, atol=1e-7)
    np.testing.assert_allclose(curves.b[1], 1 - q - q ** 2 / 8 + q ** 3 / 64, atol=1e-7)


def test_ince_strutt_curves_are_read_only_and_speak_json():
    import json

    curves = ince_strutt_curves(1.0, orders=2, points=3)
    with pytest.raises(ValueError):
        curves.a[1, 1] = 0.0
    d = curves.as_dict()
    assert d["orders"] == 2 and d["q_max"] == 1.0 and d["b"][0] == [None, None, None]
    assert d["a"][1][-1] == pytest.approx(mathieu_a(1, 1.0), rel=1e-12)
    assert curves.as_dict(series=False) == {"orders": 2, "q_max": 1.0}
    json.dumps(d, allow_nan=False)


@pytest.mark.parametrize("kw,name", [(dict(q_max=0.0), "q_max"), (dict(q_max=float("nan")), "q_max"),
                                     (dict(orders=0), "orders"), (dict(orders=2.5), "orders"),
                                     (dict(points=1), "points")])
def test_ince_strutt_curves_bad_arguments(kw, name):
    with pytest.raises(ValueError, match=name):
        ince_strutt_curves(**{"q_max": 1.0, **kw})
