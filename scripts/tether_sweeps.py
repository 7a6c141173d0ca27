"""Sweeps of the free-tether chapter (book/free_tether.md): writes src/stsbook/data/tether_sweeps.json.

Runs the free lumped-mass tether (stsbook.tether.chain_integration.run_chain) and the theories it referees
(stsbook.tether.chain_theory) over:

* free: the first flexible in-plane mode at several A0/lc (below the inextensible limit) and ms/mt,
  constant length, 1 deg roll, 20 orbits; plus the Ref. 4 reel at two points;
* sine: the paper's sin(pi x/l) released from rest, its flexible part and its pitch part;
* driven: the attachment shaken at Omega_d = 4 to a steady wave of A0/lc = 0.01 ... 0.05;
* beads: the driven case at N = 10, 20, 40 (convergence in N).

Each record keeps the summary numbers and per-orbit roll maxima (small). The chapter loads the file
and re-runs one small case itself. About 10 minutes on one core.

Run:  PYTHONPATH=src .venv/bin/python scripts/tether_sweeps.py [--quick] [--out PATH]
"""
import argparse
import json
import math
import pathlib
import time

import numpy as np

from stsbook.roll.simulation import simulate as eq19_simulate
from stsbook.tether.chain_integration import run_chain
from stsbook.tether.chain_observables import fit_growth
from stsbook.tether.chain_theory import compare, first_order_roll, prescribed_wave_growth

ROLL0 = math.radians(1.0)
OUT = pathlib.Path(__file__).resolve().parents[1] / "src" / "stsbook" / "data" / "tether_sweeps.json"


def per_orbit_max(tau, phi, orbits):
    """Largest |phi| (deg) over each whole orbit."""
    orb = np.asarray(tau) / (2 * math.pi)
    return [float(np.degrees(np.max(np.abs(phi[(orb >= i - 1e-9) & (orb <= i + 1 + 1e-9)]))))
            for i in range(int(orbits))]


def record(run, omega, orbits, prescribed=True):
    c = compare(run, omega=omega)
    d = c.as_dict()
    d.update(shape=run.shape, law=run.law, natural_omega=run.natural_omega,
             roll_sub_max_deg=float(np.degrees(np.max(np.abs(run.roll)))),
             roll_mass_max_deg=float(np.degrees(np.max(np.abs(run.roll_mass)))),
             pitch_mass_max_deg=float(np.degrees(np.max(np.abs(run.pitch_mass)))),
             jacobi_rel_drift=run.jacobi_rel_drift, pull_in=run.validity.pull_in,
             slack=bool(np.min(run.min_tension) < 0), completed=run.completed)
    t, ph, _ = first_order_roll(run)
    d["env_chain_mass"] = per_orbit_max(run.tau, run.roll_mass, orbits)
    d["env_chain_sub"] = per_orbit_max(run.tau, run.roll, orbits)
    d["env_first_order"] = per_orbit_max(t, ph, orbits)
    e19 = eq19_simulate(omega, run.chain.mass_ratio, run.amplitude_ratio, ROLL0, orbits=orbits,
                        samples_per_orbit=100)
    d["eq19_growth_fit"] = fit_growth(e19.tau, e19.phi, e19.phidot)
    d["env_eq19"] = per_orbit_max(e19.tau, e19.phi, orbits)
    if prescribed:
        g, sim = prescribed_wave_growth(omega, run.chain.mass_ratio, run.amplitude_ratio, phi0=ROLL0, orbits=orbits,
                                        law="constant" if run.law == "constant" else run.law)
        d["prescribed_growth_fit"] = g
        d["env_prescribed"] = per_orbit_max(sim.tau, sim.phi, orbits)
    return d


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer points and orbits (a smoke run)")
    ap.add_argument("--out", type=pathlib.Path, default=OUT)
    args = ap.parse_args()
    q = args.quick
    t_start = time.perf_counter()
    out = {"roll0_deg": 1.0, "beads": 20, "free": [], "sine": [], "driven": [], "beads_study": []}

    mus = (0.01, 2.0) if q else (0.01, 0.1, 0.5, 2.0)
    amps = (0.01, 0.06) if q else (0.01, 0.03, 0.06, 0.09, 0.2)
    orbits = 4 if q else 20
    out["free_orbits"] = orbits
    for mu in mus:
        for a in amps:
            try:
                run = run_chain(mu, a, beads=20, orbits=orbits, shape="mode", roll0=ROLL0)
            except ValueError:          # beyond the inextensible limit for this mass ratio
                continue
            out["free"].append(record(run, run.natural_omega, orbits))
            print(f"free mu={mu} a={a}: {time.perf_counter() - t_start:.0f} s", flush=True)
    for mu, a in ((0.01, 0.03), (2.0, 0.06)):
        run = run_chain(mu, a, beads=20, orbits=orbits, shape="mode", roll0=ROLL0, law="ref4")
        out["free"].append(record(run, run.natural_omega, orbits))

    sine_orbits = 4 if q else 15
    out["sine_orbits"] = sine_orbits
    for mu in (0.01, 2.0):
        for shape in ("sine", "sine-flexible", "sine-pitch"):
            run = run_chain(mu, 0.2, beads=20, orbits=sine_orbits, shape=shape, roll0=ROLL0)
            om2 = float(run.modes_in.omega[1])
            out["sine"].append(record(run, om2, sine_orbits, prescribed=(shape == "sine")))
            print(f"sine mu={mu} {shape}: {time.perf_counter() - t_start:.0f} s", flush=True)

    drive_orbits = 6 if q else 30
    out["driven_orbits"] = drive_orbits
    out["drive_omega"] = 4.0
    for mu in ((0.01, 2.0) if q else (0.01, 0.1, 2.0)):
        for a in ((0.02,) if q else (0.01, 0.02, 0.03, 0.05)):
            run = run_chain(mu, a, beads=20, orbits=drive_orbits, drive_omega=4.0, roll0=ROLL0)
            d = record(run, 4.0, drive_orbits, prescribed=True)
            d["drive_amplitude"] = run.drive.amplitude
            out["driven"].append(d)
            print(f"driven mu={mu} a={a}: {time.perf_counter() - t_start:.0f} s", flush=True)

    for n in ((10, 20) if q else (10, 20, 40)):
        run = run_chain(0.01, 0.03, beads=n, orbits=drive_orbits, drive_omega=4.0, roll0=ROLL0)
        d = record(run, 4.0, drive_orbits, prescribed=False)
        out["beads_study"].append(d)
        print(f"beads N={n}: {time.perf_counter() - t_start:.0f} s", flush=True)

    out["seconds"] = round(time.perf_counter() - t_start, 1)
    args.out.write_text(json.dumps(out, indent=None, separators=(",", ":")) + "\n")
    print(f"wrote {args.out} in {out['seconds']} s")


if __name__ == "__main__":
    main()
