"""API parity: every public entry point refuses non-numbers, bools, None and arrays (where a single
number is needed) with one ValueError naming the parameter, never a numpy TypeError or 'got nan';
the nonlinear and linear simulations stop at the overflow guard instead of returning 1e298."""
import functools
import math

import numpy as np
import pytest

from stsbook import floquet_roll, simulate, tongue
from stsbook.model import dynamics as dy
from stsbook.roll.chart import stability_chart
from stsbook.validation import check_scalar

HOSTILE = [("'4'", "4", "a str"), ("True", True, "a bool"), ("None", None, "a NoneType"),
           ("complex", 4 + 0j, "a complex"), ("bytes", b"4", "a bytes"), ("list of str", ["4"], "a list"),
           ("object", object(), "an object")]


@pytest.mark.parametrize("label,value,kind", HOSTILE, ids=[h[0] for h in HOSTILE])
@pytest.mark.parametrize("position,name", [(0, "omega"), (1, "mass_ratio"), (2, "amplitude_ratio")])
def test_floquet_roll_refuses_non_numbers(label, value, kind, position, name):
    args = [4.0, 2.0, 0.01]
    args[position] = value
    with pytest.raises(ValueError) as exc:
        floquet_roll(*args)
    msg = str(exc.value)
    assert msg.startswith(f"{name} must be a number") and "nan" not in msg
    assert len(msg.splitlines()) == 1


@pytest.mark.parametrize("fn,args,name", [
    (floquet_roll, (np.array([3.0, 4.0]), 2.0, 0.01), "omega"),
    (floquet_roll, (4.0, [1.0, 2.0], 0.01), "mass_ratio"),
    (tongue, (1, np.array([1.0, 2.0]), 0.01), "mass_ratio"),
    (tongue, (1, 2.0, np.array([0.01])), "amplitude_ratio"),
    (tongue, (np.array([1, 2]), 2.0, 0.01), "order"),
    (functools.partial(simulate, phi0=0.02), (4.0, np.array([1.0, 2.0]), 0.01), "mass_ratio"),
])
def test_arrays_where_a_single_number_is_needed(fn, args, name):
    with pytest.raises(ValueError, match=rf"^{name} must be a single number here"):
        fn(*args)


def test_same_message_for_every_entry_point():
    msgs = set()
    for call in (lambda: floquet_roll(True, 2, 0.01), lambda: simulate(True, 2, 0.01, phi0=0.02),
                 lambda: stability_chart(True, mass_ratio=2, amplitude_ratio=0.01)):
        with pytest.raises(ValueError) as exc:
            call()
        msgs.add(str(exc.value))
    assert msgs == {"omega must be a number (got True, a bool)"}


def test_tongue_order_and_variant_refusals():
    with pytest.raises(ValueError, match="order must be a number"):
        tongue(True, 2, 0.01)
    with pytest.raises(ValueError, match="order must be an integer from 1 to 50"):
        tongue(1.5, 2, 0.01)
    with pytest.raises(ValueError, match="variant must be one of"):
        floquet_roll(4, 2, 0.01, variant=np.array(["eq23-with-omega"]))


def test_numbers_of_every_numeric_kind_are_accepted():
    for om in (4, 4.0, np.float32(4), np.int64(4), np.array(4.0)):
        assert check_scalar(om, "omega") == 4.0
    assert floquet_roll(np.int64(4), np.float32(2), 0.01).stable is False


def test_missing_results_are_none_for_scalars_nan_in_arrays():
    """The documented convention (stsbook.validation): no e-folding time at a stable point."""
    assert floquet_roll(3.0, 2.0, 0.01).e_folding_orbits is None
    chart = stability_chart(np.array([3.0, 4.0]), mass_ratio=np.array([2.0]), amplitude_ratio=0.01)
    assert math.isnan(chart.e_folding_orbits[0, 0]) and chart.e_folding_orbits[0, 1] > 0


def test_linear_simulation_stops_at_the_overflow_guard():
    # Omega = 4, A0/lc = 0.2, ms/mt = 0.01: the linear roll e-folds every ~0.4 orbit, so 600 orbits
    # would reach ~1e300 rad; the guard stops the run once a state variable exceeds STATE_BOUND.
    r = dy.simulate_linear(mass_ratio=0.01, amplitude_ratio=0.2, omega=4.0, phi0=np.radians(1.0), orbits=60,
                           samples_per_orbit=20)
    assert not r.completed and "exceeded" in r.message and "overflow guard" in r.message
    assert np.all(np.isfinite(r.phi)) and np.max(np.abs(r.phi)) <= 1.01 * dy.STATE_BOUND
    # and a run that stays small completes
    ok = dy.simulate_linear(mass_ratio=0.01, amplitude_ratio=0.2, omega=4.0, phi0=np.radians(1.0), orbits=1,
                            samples_per_orbit=20)
    assert ok.completed and ok.message == "completed"
