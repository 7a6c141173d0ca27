"""``stsbook roll``: Floquet analysis of the roll equation at one point."""
from __future__ import annotations

from stsbook.cli.atmosphere_options import add_atmosphere_args, drag_model_from_args, given_atmosphere_options
from stsbook.cli.arguments import (UsageError, add_model_args, add_physics_args, add_variant, model_options,
                                   resolve_physical)
from stsbook.cli.output import emit_json, physical_json, point_text, print_verdict
from stsbook.floquet import trace_case
from stsbook.results import jsonable
from stsbook.roll.floquet import floquet_roll


def register(sub):
    """Add the ``stsbook roll`` subcommand (Floquet analysis of the roll equation at one point) and its options to the parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``stsbook`` parser; :func:`stsbook.cli.build_parser` passes it to
        the ``register`` of every module of :mod:`stsbook.cli`.
    """
    p = sub.add_parser("roll", help="Floquet stability of the roll equation at one (Omega, ms/mt, A0/lc)",
                       description="Floquet analysis of phi'' + [4 - B0 Omega sin(Omega tau)] phi = 0 "
                                   "(Eqs. 19-26) at one point: monodromy trace, multipliers, exponent "
                                   "and e-folding time in orbits.")
    add_physics_args(p, physical=True)
    add_variant(p)
    add_model_args(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    g = p.add_argument_group("drag (stsbook.environment.drag_floquet)")
    g.add_argument("--drag", action="store_true",
                   help="add the linearised rotating-atmosphere drag about the drag-tilted equilibrium: "
                        "roll damping and stiffness (JSON gains drag_damping_per_radian, tilt_deg, ...)")
    add_atmosphere_args(g)
    p.set_defaults(func=_run)


def _run_consistent(args, length, law):
    """``--model consistent``: the first-order roll equation of :mod:`stsbook.consistent.roll`."""
    from stsbook.consistent.roll import consistent_roll

    r = consistent_roll(args.omega, args.mass_ratio, args.amplitude, model="consistent", length=length,
                        law=law)
    if args.json:
        out = r.as_dict()
        out.update(variant="eq23-with-omega", exponent_per_radian=r.growth_rate, multipliers=jsonable(r.multipliers))
        out.update(physical_json(args.physical))
        emit_json(out)
        return 0
    law = f", law {r.law}" if r.length == "controlled" else ""
    print(f"{point_text(r)} (consistent model, length {r.length}{law})")
    print(f"  pumping B_eff = {r.pumping:.6g} = {r.pumping_ratio:.6g} x Eq. 19's B0 = {r.b0:.6g}")
    print(f"  Mathieu a = {r.mathieu_a:.10g}, q = {r.mathieu_q:.6g};  trace = {r.trace:.15g}")
    print_verdict(r.stable, r.e_folding_orbits, growth_per_radian=r.growth_rate)
    return 0


def _run(args):
    args.physical = resolve_physical(args)
    if not args.drag and given_atmosphere_options(args):
        raise UsageError(f"{given_atmosphere_options(args)[0]} needs --drag")
    length, law = model_options(args)
    if args.model == "consistent":
        if args.drag:
            raise UsageError("--drag needs --model paper")
        return _run_consistent(args, length, law)
    r = floquet_roll(args.omega, args.mass_ratio, args.amplitude, variant=args.variant)
    d = None
    if args.drag:
        from stsbook.environment.drag_floquet import floquet_roll_drag

        d = floquet_roll_drag(r.omega, r.mass_ratio, r.amplitude_ratio, model=drag_model_from_args(args),
                              variant=args.variant)
    if args.json:
        out = r.as_dict()
        if d is not None:
            out.update(d.with_drag_dict())
        out.update(physical_json(args.physical))
        emit_json(out)
        return 0
    print(f"{point_text(r)} ({r.variant})")
    print(f"  B0 = {r.b0:.6g};  Mathieu a = {r.mathieu_a:.10g}, q = {r.mathieu_q:.6g}")
    print(f"  trace Z(T) = {r.trace:.15g}   [{trace_case(r.trace)}]")
    print(f"  trace - 2 = {r.trace_minus_2:.6e},  trace + 2 = {r.trace_plus_2:.6e}")
    print("  multipliers: " + ", ".join(f"{s.real:.12g}{s.imag:+.12g}j" for s in r.multipliers))
    print_verdict(r.stable, r.e_folding_orbits, growth_per_radian=r.exponent_per_radian)
    if d is not None:
        print(f"  with drag: tilt {d.tilt_deg:.4g} deg, roll damping {d.damping_per_radian:.4e} per radian, "
              f"roll frequency {d.roll_frequency:.6g}")
        print(f"  with drag: growth {d.growth_rate:.6e} per radian -> "
              + ("STABLE (the roll decays)" if d.stable else f"UNSTABLE, e-folding {d.e_folding_orbits:.6g} orbits"))
    return 0
