"""Benchmark: the inextensible chain (stsbook.tether) against an explicit elastic-chain run.

The free-vibration case of issue 12: N = 20 beads, ms/mt = 0.01, the first flexible in-plane mode
at A0/lc = 0.01 (equal mean-square mapping) with a 1 deg roll, constant length, 10 orbits.

* ours: the inextensible chain (one tridiagonal LAPACK solve per right-hand side, not stiff),
  solve_ivp DOP853 at rtol = 1e-9 for the full 10 orbits;
* baseline: plain solve_ivp DOP853 on the same chain with elastic links stiff enough to be the
  same model at that accuracy (EA = 1e4 T0: the elastic and inextensible answers then differ by
  ~1e-6 lc, the size of the integration error), at the same tolerance. Its axial waves are
  sqrt(EA/T) = 100 times faster than the transverse ones, so DOP853 crawls: it is timed over
  a short span and extrapolated to 10 orbits (printed as such).

Both are timed in the same run; the script prints the ratio and the accuracy of each
(against a tight rtol = 1e-12 inextensible reference over the short span).

Run:  .venv/bin/python benchmarks/bench_tether.py [--span 0.1] [--stiffness 1e4]
"""
import argparse
import math
import time

import numpy as np
from scipy.integrate import solve_ivp

from stsbook.tether import chain as ch
from stsbook.tether.chain_elastic import spring_rhs
from stsbook.tether.chain_initial import displacement, place_chain
from stsbook.tether.chain_integration import run_chain


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--beads", type=int, default=20)
    ap.add_argument("--orbits", type=float, default=10.0)
    ap.add_argument("--span", type=float, default=0.1, help="orbits of the timed baseline span")
    ap.add_argument("--stiffness", type=float, default=1e4, help="EA / T0 of the elastic baseline")
    ap.add_argument("--rtol", type=float, default=1e-9)
    args = ap.parse_args()
    mu, amp, n = 0.01, 0.01, args.beads

    t0 = time.perf_counter()
    run = run_chain(mu, amp, beads=n, orbits=args.orbits, shape="mode", roll0=math.radians(1.0),
                    rtol=args.rtol, atol=args.rtol * 1e-2)
    t_ours = time.perf_counter() - t0

    c = ch.make_chain(mu, beads=n)
    r0, _ = place_chain(c, displacement(c, amp, shape="mode", mode=2), roll0=math.radians(1.0))
    y0 = np.concatenate((r0.ravel(), np.zeros(3 * n), [c.link, 0.0]))
    span = 2 * math.pi * args.span
    ref = solve_ivp(ch.constraint_rhs(c), (0, span), y0, method="DOP853", rtol=1e-12, atol=1e-14)
    short = solve_ivp(ch.constraint_rhs(c), (0, span), y0, method="DOP853", rtol=args.rtol,
                      atol=args.rtol * 1e-2)
    ea = args.stiffness * c.equilibrium_tension()[0]
    t0 = time.perf_counter()
    base = solve_ivp(spring_rhs(c, ea), (0, span), y0, method="DOP853", rtol=args.rtol,
                     atol=args.rtol * 1e-2)
    t_base = (time.perf_counter() - t0) * args.orbits / args.span
    err_ours = np.max(np.abs(short.y[:3 * n, -1] - ref.y[:3 * n, -1]))
    err_base = np.max(np.abs(base.y[:3 * n, -1] - ref.y[:3 * n, -1]))

    print(f"case: N = {n}, ms/mt = {mu}, mode 2 at A0/lc = {amp}, roll 1 deg, {args.orbits:g} orbits")
    print(f"inextensible chain, DOP853 rtol={args.rtol:g}: {t_ours:8.2f} s "
          f"({run.tau.size} samples, Jacobi drift {run.jacobi_rel_drift:.1e})")
    print(f"elastic chain EA = {args.stiffness:g} T0, DOP853 rtol={args.rtol:g}: {t_base:8.2f} s "
          f"(extrapolated from {args.span:g} orbit, {base.nfev} evaluations)")
    print(f"position error after {args.span:g} orbit vs rtol=1e-12 inextensible reference: "
          f"ours {err_ours:.1e} lc, elastic {err_base:.1e} lc")
    print(f"speed ratio (elastic DOP853 / ours): {t_base / t_ours:.1f}x")


if __name__ == "__main__":
    main()
