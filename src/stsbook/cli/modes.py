"""``stsbook modes``: natural frequencies of the tether's transverse modes at one ms/mt."""
from __future__ import annotations

from stsbook import validation as _v
from stsbook.cli import output
from stsbook.cli.arguments import add_variant, finite_float
from stsbook.cli.output import emit_json
from stsbook.results import jsonable
from stsbook.tether.mode_tongues import mode_vs_tongue
from stsbook.tether.mode_frequencies import tether_modes
from stsbook.tether.transverse_galerkin import MAX_COUNT, MAX_MASS_RATIO, PLANES


def register(sub):
    """Add the ``stsbook modes`` subcommand (the tether's transverse mode frequencies) and its options to the parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``stsbook`` parser; :func:`stsbook.cli.build_parser` passes it to
        the ``register`` of every module of :mod:`stsbook.cli`.
    """
    p = sub.add_parser("modes", help="transverse tether modes under gravity-gradient tension at one ms/mt",
                       description="Frequencies Omega_k = omega_k/omega_c of the transverse modes of the "
                                   "tether (fixed at the Shuttle, subsatellite as end mass, tension "
                                   "3 omega_c^2 [ms l + rho (l^2 - x^2)/2]), in the orbital plane and out "
                                   "of it. Mode 1 is the rigid libration (sqrt 3 in plane, 2 out of plane). "
                                   "With --amplitude, each flexible mode is compared with its nearest roll "
                                   "instability tongue (exact edges).")
    p.add_argument("--mass-ratio", type=finite_float, required=True,
                   help=f"{_v.MASS_TEXT[0]}, in [0, {MAX_MASS_RATIO:g}]")
    p.add_argument("--count", type=int, default=4, help=f"number of modes per plane, 1 to {MAX_COUNT} (default 4)")
    p.add_argument("--amplitude", type=finite_float, default=None,
                   help="A0/lc in [0, 1): also test each flexible mode against the roll tongues")
    add_variant(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_run)


def _run(args):
    sets = {plane: tether_modes(args.mass_ratio, count=args.count, plane=plane) for plane in PLANES}
    out = {"mass_ratio": args.mass_ratio, "count": args.count}
    out.update({plane: jsonable(m.omega) for plane, m in sets.items()})
    hits = None
    worst = max(m.change for m in sets.values())
    if worst > 1e-10:
        output.note(f"the frequencies are accurate to about {worst:.1g} relative here (the rounding limit "
                    f"of double precision at ms/mt = {args.mass_ratio:g} with {args.count} modes)")
    if args.amplitude is not None:
        hits = {plane: [mode_vs_tongue(args.mass_ratio, args.amplitude, mode=k, plane=plane, variant=args.variant)
                        for k in range(2, args.count + 1) if sets[plane].omega[k - 1] <= _v.OMEGA_MAX]
                for plane in PLANES}
        beyond = sorted({k for plane in PLANES for k in range(2, args.count + 1)
                         if sets[plane].omega[k - 1] > _v.OMEGA_MAX})
        if beyond:
            output.note(f"modes {beyond[0]}-{beyond[-1]} have Omega > {_v.OMEGA_MAX:g}, beyond the roll model's "
                        f"range; they are not compared with the tongues")
        out["amplitude_ratio"] = args.amplitude
        out["variant"] = args.variant
        out["tongues"] = hits
    if args.json:
        emit_json(out)
        return 0
    print(f"Transverse tether modes at ms/mt = {args.mass_ratio:g}  (Omega_k = omega_k / omega_c)")
    print(f"  {'k':>2}  {'in plane':>16}  {'out of plane':>16}")
    for k in range(args.count):
        note = "   rigid: pitch / roll libration" if k == 0 else ""
        print(f"  {k + 1:>2}  {out['in_plane'][k]:16.10f}  {out['out_of_plane'][k]:16.10f}{note}")
    if hits is not None:
        print(f"Roll tongues at A0/lc = {args.amplitude:g} ({args.variant}):")
        for plane, hs in hits.items():
            for h in hs:
                verdict = "INSIDE" if h.inside else "outside"
                print(f"  {plane:>12} mode {h.mode}: Omega = {h.omega:.6f}, tongue n = {h.order} "
                      f"[{h.omega_low:.6f}, {h.omega_high:.6f}]  {verdict}")
    return 0
