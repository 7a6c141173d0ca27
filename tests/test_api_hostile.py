"""Hostile input to the public functions of stsbook's physics subpackages.

The promise (developers' guide): bad input to the API gets a ValueError whose one-line message
names the parameter, never another exception (ZeroDivisionError, TypeError, LinAlgError, ...) and
never a silent wrong number. Each case below calls one function with valid keyword arguments, then
replaces one numeric argument at a time by a hostile value: negative, NaN, infinite, a string,
None; and zero, which is either refused the same way or gives a finite result. Numbers that may take
any real value (initial conditions, angles) are attacked with non-numbers only. KNOWN_GAPS lists the
cases still open (strict xfails, so a fix shows up as a failure until its entry is removed).
"""
import math

import numpy as np
import pytest

from stsbook.consistent import chart as cc
from stsbook.consistent import modal
from stsbook.consistent import response as resp
from stsbook.consistent import roll as cr
from stsbook.consistent import second_order as so
from stsbook.consistent import variational as va
from stsbook.environment import density as den
from stsbook.environment import drag as dr
from stsbook.environment import drag_floquet as dfl
from stsbook.environment import drag_loads as dlo
from stsbook.environment import equilibrium as deq
from stsbook.environment import forced_roll as fr
from stsbook.environment import generalized_forces as gf
from stsbook.environment import verdict as ver
from stsbook.inplane import chart as ich
from stsbook.inplane import control as ctl
from stsbook.inplane import floquet as ifl
from stsbook.inplane import forced as ifo
from stsbook.inplane import pitch_length as pl
from stsbook.inplane import resonances as res
from stsbook.inplane import roll_coupling as rc
from stsbook.model import dynamics as dy
from stsbook.model import roll_drive as rd
from stsbook.model import roll_lock as rl
from stsbook.roll import chart as rch
from stsbook.roll import equation as req
from stsbook.roll import floquet as rfl
from stsbook.roll import historical as hi
from stsbook.roll import mathieu as ma
from stsbook.roll import simulation as rsim
from stsbook.roll import tongues as to
from stsbook.tether import chain as ch
from stsbook.tether import chain_modes as cm
from stsbook.tether import chain_initial as cin
from stsbook.tether import chain_theory as th
from stsbook.tether import mode_chart as mch
from stsbook.tether import mode_tongues as mt
from stsbook.tether import mode_frequencies as md
from stsbook.tether import transverse_galerkin as tg

POINT = dict(omega=4.0, mass_ratio=0.01, amplitude_ratio=0.01)
TRIPLE = ("omega", "mass_ratio", "amplitude_ratio")
#: values any real number may take (initial conditions, angles): only non-numbers are refused
NONFINITE = (math.nan, math.inf, "4", None)
CHAIN = ch.make_chain(0.01, beads=6)
#: an optional mass ratio whose None means "the model's own subsatellite mass": None is valid
OPTIONAL_MASS = (-1.0, math.nan, math.inf, "4", 0)

#: (label, function, valid keyword arguments, the numeric arguments to attack[, the values to try])
CASES = [
    ("inplane_response", resp.inplane_response, dict(POINT, law="none"), ("omega", "mass_ratio", "amplitude_ratio")),
    ("constant_length_pitch", resp.constant_length_pitch, dict(POINT, model="paper"),
     ("omega", "mass_ratio", "amplitude_ratio")),
    ("pumping", cr.pumping, dict(POINT), ("omega", "mass_ratio", "amplitude_ratio")),
    ("consistent_roll", cr.consistent_roll, dict(POINT), ("omega", "mass_ratio", "amplitude_ratio")),
    ("direct_floquet", cr.direct_floquet, dict(POINT, rtol=1e-8, atol=1e-10),
     ("omega", "mass_ratio", "amplitude_ratio", "rtol", "atol")),
    ("pumping_grid", cc.pumping_grid, dict(omega=[4.0], mass_ratio=[0.01], amplitude_ratio=0.01),
     ("omega", "mass_ratio", "amplitude_ratio")),
    ("consistent_chart", cc.consistent_chart, dict(omega=[4.0, 4.1], mass_ratio=[0.01], amplitude_ratio=0.01),
     ("omega", "mass_ratio", "amplitude_ratio")),
    ("consistent_tongue", cc.consistent_tongue, dict(order=1, mass_ratio=0.01, amplitude_ratio=0.01),
     ("order", "mass_ratio", "amplitude_ratio")),
    ("mode_moments", modal.mode_moments, dict(mass_ratio=0.01, count=2, amplitude_ratio=0.001),
     ("mass_ratio", "count", "amplitude_ratio")),
    ("first_moment_floquet", th.first_moment_floquet,
     dict(omega=4.0, first_moment_amplitude=0.01, inertia=0.34), ("omega", "first_moment_amplitude", "inertia")),
    ("consistent_growth", th.consistent_growth, dict(omega=4.2, mass_ratio=0.01, amplitude_ratio=0.05, beads=6),
     ("omega", "mass_ratio", "amplitude_ratio", "mode", "beads")),
    ("eq19_growth", th.eq19_growth, dict(POINT), ("omega", "mass_ratio", "amplitude_ratio")),
    ("amplitude_limits", th.amplitude_limits, dict(mass_ratio=0.01, beads=6), ("mass_ratio", "beads", "mode")),
    ("harmonic_amplitude", th.harmonic_amplitude,
     dict(tau=np.linspace(0, 20, 200), signal=np.sin(4.0 * np.linspace(0, 20, 200)), omega=4.0), ("omega",)),
    ("make_chain", ch.make_chain, dict(mass_ratio=0.01, beads=6), ("mass_ratio", "beads")),
    ("chain_modes", cm.chain_modes, dict(mass_ratio=0.01, beads=6, count=2), ("mass_ratio", "beads", "count")),
    ("displacement", cin.displacement, dict(chain=CHAIN, amplitude_ratio=0.01, mode=2),
     ("amplitude_ratio", "mode")),
    ("forced_response", cin.forced_response, dict(chain=CHAIN, drive_omega=4.0), ("drive_omega",)),
    ("tether_modes", md.tether_modes, dict(mass_ratio=0.01, count=2), ("mass_ratio", "count", "tol")),
    ("natural_frequencies", md.natural_frequencies, dict(mass_ratio=0.01, count=2), ("mass_ratio", "count", "tol")),
    ("heavy_frequencies", md.heavy_frequencies, dict(mass_ratio=2.0, count=2), ("mass_ratio", "count")),
    ("galerkin_frequencies", tg.galerkin_frequencies, dict(mass_ratio=0.01, n_basis=8, count=2),
     ("mass_ratio", "n_basis", "count")),
    ("tension", tg.tension, dict(s=np.linspace(0, 1, 5), mass_ratio=0.01), ("mass_ratio",)),
    ("mode_vs_tongue", mt.mode_vs_tongue, dict(mass_ratio=0.01, amplitude_ratio=0.01),
     ("mass_ratio", "amplitude_ratio", "mode")),
    ("tongue_crossings", mt.tongue_crossings, dict(mass_ratio=0.01, amplitude_ratio=0.01, count=2),
     ("mass_ratio", "amplitude_ratio", "count")),
    ("critical_amplitude", mt.critical_amplitude, dict(mass_ratio=0.01), ("mass_ratio", "mode")),
    ("critical_mass_ratio", mt.critical_mass_ratio, dict(amplitude_ratio=0.2), ("amplitude_ratio", "mode")),
    ("nearest_tongue_order", mt.nearest_tongue_order, dict(omega=4.0), ("omega",)),
    ("inplane_along_modes", mt.inplane_along_modes, dict(mass_ratios=[0.01], amplitude_ratio=0.01),
     ("mass_ratios", "amplitude_ratio")),
    ("mode_table", modal.mode_table, dict(mass_ratios=[0.01], count=2), ("count", "amplitude_ratio")),
    ("galerkin_matrices", tg.galerkin_matrices, dict(mass_ratio=0.01, n_basis=8), ("mass_ratio", "n_basis")),
    # the nonlinear references: only the arguments refused before any integration
    ("periodic_orbit", va.periodic_orbit, dict(POINT, length="constant"), ("tol", "iterations")),
    ("nonlinear_roll", va.nonlinear_roll, dict(POINT, length="constant"), ("delta",)),
    ("tongue_scan", so.tongue_scan, dict(omegas=[2.0], mass_ratio=0.01, amplitude_ratio=0.01), ("omegas",)),
    # a roll may be negative; zero leaves no growth to fit
    ("prescribed_wave_growth", th.prescribed_wave_growth, dict(POINT, phi0=0.01, orbits=0.5), ("phi0",),
     (math.nan, math.inf, "4", None, 0)),
    # stsbook.inplane
    ("inplane_forced_response", rc.inplane_forced_response, dict(POINT), TRIPLE),
    ("coupled_roll_floquet", rc.coupled_roll_floquet, dict(POINT), TRIPLE),
    ("nonlinear_roll_floquet", rc.nonlinear_roll_floquet, dict(POINT), TRIPLE + ("settle_periods", "delta")),
    ("matrix_with_roll", rc.matrix_with_roll, dict(POINT, tau=0.3), TRIPLE),
    ("matrix_with_roll tau", rc.matrix_with_roll, dict(POINT, tau=0.3), ("tau",), NONFINITE),
    ("matrix", pl.matrix, dict(POINT, tau=0.3), TRIPLE),
    ("matrix tau", pl.matrix, dict(POINT, tau=0.3), ("tau",), NONFINITE),
    ("forcing", pl.forcing, dict(POINT, tau=0.3), TRIPLE),
    ("forcing tau", pl.forcing, dict(POINT, tau=0.3), ("tau",), NONFINITE),
    ("coefficients", pl.coefficients, dict(mass_ratio=0.01, amplitude_ratio=0.01), ("mass_ratio", "amplitude_ratio")),
    ("constant_matrix", pl.constant_matrix, dict(mass_ratio=0.01), ("mass_ratio",)),
    ("first_order_matrices", pl.first_order_matrices, dict(POINT), TRIPLE),
    ("max_amplitude", pl.max_amplitude, dict(mass_ratio=0.01), ("mass_ratio",)),
    ("mass_coefficients", ctl.mass_coefficients, dict(mass_ratio=0.01), ("mass_ratio",)),
    ("rigid_matrices", ctl.rigid_matrices, dict(mass_ratio=0.01), ("mass_ratio",)),
    ("closed_loop_matrix", ctl.closed_loop_matrix, dict(mass_ratio=0.01, law="ref4"), ("mass_ratio",)),
    ("ref4_law", ctl.ref4_law, dict(mass_ratio=0.01), ("mass_ratio", "r")),
    ("rupp_law", ctl.rupp_law, dict(mass_ratio=0.01), ("mass_ratio",)),
    ("stiffness_only_law", ctl.stiffness_only_law, dict(mass_ratio=0.01), ("mass_ratio",)),
    ("law_by_name", ctl.law_by_name, dict(name="ref4", mass_ratio=0.01), ("mass_ratio",)),
    ("floquet_inplane", ifl.floquet_inplane, dict(POINT), TRIPLE + ("rtol", "atol", "tol")),
    ("magnus_monodromy", ifl.magnus_monodromy, dict(POINT, steps=64), TRIPLE + ("steps",)),
    ("forced_response", ifo.forced_response, dict(POINT, samples=11), TRIPLE + ("samples", "rtol", "atol")),
    ("forced_amplitudes", ifo.forced_amplitudes, dict(POINT, steps=64), TRIPLE + ("steps",)),
    ("inplane_chart", ich.inplane_chart, dict(omega=[4.0], mass_ratio=[0.01], amplitude_ratio=0.01, steps=64),
     TRIPLE + ("steps",)),
    ("growth_scan", ich.growth_scan, dict(mass_ratio=0.01, amplitude_ratio=0.01, laws={"ref4": ctl.ref4_law}, n=5, steps=32),
     ("mass_ratio", "amplitude_ratio", "n", "steps")),
    # omega = 5: a finite critical amplitude (at omega = 4 it is inf, "none below the bound", for ms/mt
    # from 0 to 0.01), so a zero mass ratio is seen to give a finite number
    ("inplane critical_amplitude", ich.critical_amplitude, dict(omega=5.0, mass_ratio=0.01, steps=64, iterations=8),
     ("omega", "mass_ratio", "steps", "iterations", "tol")),
    ("natural_frequencies inplane", res.natural_frequencies, dict(mass_ratio=0.01), ("mass_ratio",)),
    ("predicted_resonances", res.predicted_resonances, dict(mass_ratio=0.01),
     ("mass_ratio", "omega_min", "omega_max")),
    ("averaged_growth", res.averaged_growth, dict(POINT), TRIPLE),
    ("first_order_tongues", res.first_order_tongues, dict(mass_ratio=0.01, amplitude_ratio=0.01),
     ("mass_ratio", "amplitude_ratio", "omega_min", "omega_max")),
    # stsbook.roll
    ("b0", req.b0, dict(mass_ratio=0.01, amplitude_ratio=0.01), ("mass_ratio", "amplitude_ratio")),
    ("mathieu_parameters", req.mathieu_parameters, dict(POINT), TRIPLE),
    # req.coefficient is not attacked: it is the inner kernel of the roll ODE's right-hand side
    # (called once per integrator step) and trusts its callers, which check omega, B0's inputs and
    # tau (simulate, roll_only, orbit_map...). Checking there would cost ~12 us against its 0.35 us.
    ("floquet_roll", rfl.floquet_roll, dict(POINT), TRIPLE),
    ("rk4_monodromy", hi.rk4_monodromy, dict(POINT, steps=64), TRIPLE + ("steps",)),
    ("historical_trace", hi.historical_trace, dict(POINT, steps=[64]), TRIPLE),
    ("apparent_e_folding_orbits", hi.apparent_e_folding_orbits, dict(trace=3.0, omega=4.0), ("omega",)),
    ("roll simulate", rsim.simulate, dict(POINT, phi0=0.01, orbits=0.5),
     TRIPLE + ("orbits", "samples_per_orbit", "rtol", "atol")),
    ("roll simulate phi0", rsim.simulate, dict(POINT, phi0=0.01, orbits=0.5), ("phi0", "phidot0"), NONFINITE),
    ("tongue", to.tongue, dict(order=1, mass_ratio=0.01, amplitude_ratio=0.01), ("order", "mass_ratio", "amplitude_ratio")),
    ("tongues", to.tongues, dict(orders=[1], mass_ratio=0.01, amplitude_ratio=0.01),
     ("orders", "mass_ratio", "amplitude_ratio")),
    ("tongue_curves", to.tongue_curves, dict(orders=[1], mass_ratios=[0.01], amplitude_ratio=0.01),
     ("orders", "mass_ratios", "amplitude_ratio")),
    ("peak_growth", to.peak_growth, dict(order=1, mass_ratio=0.01, amplitude_ratio=0.01),
     ("order", "mass_ratio", "amplitude_ratio")),
    ("stability_chart", rch.stability_chart, dict(omega=[4.0, 4.1], mass_ratio=[0.01], amplitude_ratio=0.01), TRIPLE),
    ("paper_chart", rch.paper_chart, dict(amplitude_ratio=0.01, n=4, orders=(1, 2), curve_points=2),
     ("amplitude_ratio", "n", "curve_points")),
    ("modes_on_chart", mch.modes_on_chart, dict(amplitude_ratio=0.01, n=4, orders=(1,), count=2,
                                                curve_points=2), ("amplitude_ratio", "n", "count", "curve_points")),
    ("characteristic_value", ma.characteristic_value, dict(n=1, q=0.1), ("n",)),
    ("tongue_width_asymptotic", ma.tongue_width_asymptotic, dict(order=1, q=0.1), ("order",)),
    ("ince_strutt_curves", ma.ince_strutt_curves, dict(q_max=0.5, orders=2, points=3),
     ("q_max", "orders", "points")),
    # stsbook.model
    ("dynamics simulate", dy.simulate, dict(POINT, orbits=0.2, samples_per_orbit=20),
     TRIPLE + ("orbits", "samples_per_orbit", "rtol", "atol", "max_roll")),
    ("dynamics simulate initial", dy.simulate, dict(POINT, orbits=0.2, samples_per_orbit=20),
     ("phi0", "theta0", "eps0", "phi_rate0", "theta_rate0", "eps_rate0", "tau0"), NONFINITE),
    ("simulate_linear", dy.simulate_linear, dict(POINT, orbits=0.2, samples_per_orbit=20),
     TRIPLE + ("orbits", "samples_per_orbit", "rtol", "atol")),
    ("simulate_linear initial", dy.simulate_linear, dict(POINT, orbits=0.2, samples_per_orbit=20),
     ("phi0", "theta0", "eps0", "phi_rate0", "theta_rate0", "eps_rate0"), NONFINITE),
    ("roll_drive", rd.roll_drive, dict(POINT, orbits=0.2, samples_per_orbit=20),
     TRIPLE + ("orbits", "samples_per_orbit", "theta_tol", "eps_tol", "rtol", "atol")),
    ("roll_drive phi0", rd.roll_drive, dict(POINT, orbits=0.2, samples_per_orbit=20), ("phi0",), NONFINITE),
    ("roll_only", rl.roll_only, dict(POINT, phi0=0.01, orbits=0.5),
     TRIPLE + ("orbits", "damping", "samples_per_orbit", "rtol", "atol")),
    ("roll_only phi0", rl.roll_only, dict(POINT, phi0=0.01, orbits=0.5), ("phi0",), NONFINITE),
    ("run_case", rl.run_case, dict(name="x", model="roll only", orbits=1.5), TRIPLE + ("orbits", "samples_per_orbit")),
    ("roll_frequency", rl.roll_frequency, dict(amplitude=0.1), ("amplitude",)),
    ("detuning_amplitude", rl.detuning_amplitude, dict(omega=4.0, mass_ratio=0.01, amplitude_ratio=0.2), TRIPLE),
    # stsbook.environment
    ("density", den.density, dict(altitude_m=200e3), ("altitude_m", "scale")),
    ("mean_free_path", den.mean_free_path, dict(altitude_m=200e3), ("altitude_m",)),
    ("molar_mass", den.molar_mass, dict(altitude_m=200e3), ("altitude_m",)),
    ("temperature", den.temperature, dict(altitude_m=200e3), ("altitude_m",)),
    ("speed_ratio", den.speed_ratio, dict(speed=7800.0, altitude_m=200e3), ("speed", "altitude_m")),
    ("cd_cylinder", dr.cd_cylinder, dict(s=8.0), ("s", "wall_to_gas_temperature")),
    ("cd_sphere", dr.cd_sphere, dict(s=8.0), ("s", "wall_to_gas_temperature")),
    ("kevlar_diameter", dr.kevlar_diameter, dict(linear_density_kg_m=1e-3), ("linear_density_kg_m",)),
    ("roll_inertia", dr.roll_inertia, dict(model=dr.DragModel(), mass_ratio=0.01), ("mass_ratio",), OPTIONAL_MASS),
    ("DragModel", dr.DragModel, dict(),
     ("altitude_m", "tether_length_m", "tether_mass_kg", "subsatellite_mass_kg", "tether_diameter_m",
      "subsatellite_diameter_m", "inclination_deg", "wall_temperature_k", "density_scale", "diurnal_amplitude")),
    ("mathieu_growth", dfl.mathieu_growth, dict(a=1.0, q=0.1), ("a",), NONFINITE),
    ("load_scales", dlo.load_scales, dict(mass_ratio=0.01), ("mass_ratio",)),
    ("fig4_forcing", fr.fig4_forcing, dict(mass_ratio=0.01, harmonics=4), ("mass_ratio", "harmonics")),
    ("fig4_case", fr.fig4_case, dict(POINT, orbits=1), TRIPLE + ("orbits",)),
    ("fig4_case", fr.fig4_case, dict(POINT, orbits=1), ("phi0_deg",), NONFINITE),
    ("time_to_amplitude", fr.time_to_amplitude, dict(orbits=np.linspace(0, 1, 5), phi=np.linspace(0, 1, 5),
                                                     amplitude=0.5), ("amplitude",)),
    ("roll_forcing", gf.roll_forcing, dict(mass_ratio=0.01, samples=16, harmonics=4, nodes=8),
     ("samples", "harmonics", "nodes")),
    # mass_ratio=None is the documented default (the model's own subsatellite mass), so it is not attacked
    ("roll_forcing", gf.roll_forcing, dict(mass_ratio=0.01, samples=16, harmonics=4, nodes=8),
     ("mass_ratio",), OPTIONAL_MASS),
    ("generalized_forces", gf.generalized_forces, dict(tau=0.3, nodes=8), ("nodes",)),
    ("generalized_forces angles", gf.generalized_forces, dict(tau=0.3, nodes=8), ("tau", "pitch", "roll"), NONFINITE),
    ("drag roll_frequency", deq.roll_frequency, dict(theta=0.01), ("theta", "theta_rate"), NONFINITE),
    ("consistent_pumping", ver.consistent_pumping, dict(POINT), TRIPLE),
]

HOSTILE = (-1.0, math.nan, math.inf, "4", None)

#: Known gaps, (label, parameter): the values still accepted or answered by another exception.
#: Each is a strict xfail: once fixed, the test fails until the entry is removed.
KNOWN_GAPS = {
}


def _attacks():
    for label, fn, kw, names, *values in CASES:
        for name in names:
            for value in (values[0] if values else HOSTILE + (0,)):
                gap = any(value is v or value == v or (v != v and value != value)
                          for v in KNOWN_GAPS.get((label, name), ()))
                marks = [pytest.mark.xfail(strict=True, reason="known gap")] if gap else []
                yield pytest.param(fn, kw, name, value, id=f"{label}-{name}={value!r}", marks=marks)


def _hostile(kw, name, value):
    out = dict(kw)
    out[name] = [value] if isinstance(kw.get(name), list) else value
    return out


@pytest.mark.parametrize("fn,kw,name,value", list(_attacks()))
def test_hostile_input_is_refused_with_the_parameter_named(fn, kw, name, value):
    try:
        result = fn(**_hostile(kw, name, value))
    except ValueError as e:
        msg = str(e)
        assert name.removesuffix("s") in msg, msg        # "omegas" may be named per element
        assert "\n" not in msg
        return
    assert value == 0 and name != "phi0", f"{name}={value!r} was accepted"
    # zero is valid here: the result must be a finite number, not a silent NaN
    parts = [] if hasattr(result, "as_dict") else result if isinstance(result, tuple) else [result]
    numbers = [v for part in parts for v in np.atleast_1d(np.asarray(part, dtype=object)).ravel()
               if isinstance(v, (int, float, np.floating))]
    assert all(np.isfinite(v) for v in numbers), result
