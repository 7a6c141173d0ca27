"""Atmosphere and drag options shared by ``stsbook simulate --atmosphere`` and ``stsbook roll --drag``."""
from __future__ import annotations

from stsbook.cli.arguments import UsageError, finite_float

#: (dest, flag, DragModel field, factor to SI, valid range (lo, hi), help)
ATMOSPHERE_OPTIONS = (
    ("inclination", "--inclination", "inclination_deg", 1.0, (0.0, 180.0),
     "orbit inclination in degrees, in [0, 180] (default 90: polar, the paper's Fig. 4 case)"),
    ("density_scale", "--density-scale", "density_scale", 1.0, (0.0, 1000.0),
     "factor on the USSA 1976 density, in [0, 1000] (default 1; solar activity swings it by several times)"),
    ("tether_diameter_mm", "--tether-diameter-mm", "tether_diameter_m", 1e-3, (0.0, 100.0),
     "tether diameter in mm, in [0, 100] (default 0.867: Kevlar line of 0.85 kg/km; TSS-1 flew 2.54)"),
    ("subsatellite_diameter_m", "--subsatellite-diameter-m", "subsatellite_diameter_m", 1.0, (0.0, 10.0),
     "subsatellite sphere diameter in m, in [0, 10] (default 1, assumed; TSS-1's satellite was 1.6)"),
    ("altitude_km", "--altitude-km", "altitude_m", 1e3, (186.0, 1000.0),
     "Shuttle altitude in km, in [186, 1000] (default 220, Ref. 3; the subsatellite hangs 100 km lower)"),
    ("drag_coefficient", "--drag-coefficient", None, 1.0, (0.0, 10.0),
     "fixed drag coefficient of tether and sphere, in [0, 10] (default: free-molecular Schaaf-Chambre)"),
)


def add_atmosphere_args(group):
    """Add the options of :data:`ATMOSPHERE_OPTIONS` (each default ``None``: the drag model's default).

    Parameters
    ----------
    group : argparse._ArgumentGroup or argparse.ArgumentParser
        Where the options go.
    """
    for dest, flag, _, _, _, text in ATMOSPHERE_OPTIONS:
        group.add_argument(flag, dest=dest, type=finite_float, default=None, help=text)


def given_atmosphere_options(args):
    """The atmosphere flags that were given on the command line.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments.

    Returns
    -------
    list of str
        The flags (e.g. ``["--inclination"]``), in the order of :data:`ATMOSPHERE_OPTIONS`.
    """
    return [flag for dest, flag, *_ in ATMOSPHERE_OPTIONS if getattr(args, dest, None) is not None]


def check_atmosphere_args(args):
    """Check every given atmosphere option against its range in :data:`ATMOSPHERE_OPTIONS`.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments.

    Raises
    ------
    UsageError
        One line naming the first flag out of range and its valid interval.
    """
    for dest, flag, _, _, (lo, hi), _ in ATMOSPHERE_OPTIONS:
        v = getattr(args, dest, None)
        if v is not None and not lo <= v <= hi:
            raise UsageError(f"{flag} must be in [{lo:g}, {hi:g}] (got {v:g})")


def drag_model_from_args(args):
    """The :class:`stsbook.environment.drag.DragModel` these options describe.

    With the physical options (``args.physical``, an STSConfig) the drag acts on that system: its
    altitude, tether length and masses (``--altitude-km`` must then agree with
    ``--orbit-altitude-km``).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments with the atmosphere options (and ``physical`` when resolved).

    Returns
    -------
    stsbook.environment.drag.DragModel
        The paper's drag model (:data:`stsbook.environment.drag.PAPER_DRAG`) with the given changes.

    Raises
    ------
    UsageError
        An option out of range, conflicting altitudes, or a model the drag module refuses.
    """
    from stsbook.environment.drag import PAPER_DRAG

    check_atmosphere_args(args)
    changes = {}
    cfg = getattr(args, "physical", None)
    if cfg is not None:
        if args.altitude_km is not None and abs(args.altitude_km * 1e3 - cfg.altitude_m) > 1e-6:
            raise UsageError(f"--altitude-km ({args.altitude_km:g}) conflicts with --orbit-altitude-km "
                             f"({cfg.altitude_m / 1e3:g}); give one of them")
        changes.update(altitude_m=cfg.altitude_m, tether_length_m=cfg.tether_length_m,
                       tether_mass_kg=cfg.tether_mass_kg, subsatellite_mass_kg=cfg.subsatellite_mass_kg)
    for dest, _, field, factor, _, _ in ATMOSPHERE_OPTIONS:
        v = getattr(args, dest, None)
        if v is None:
            continue
        if field is None:
            changes["cd_tether"] = changes["cd_subsatellite"] = v
        else:
            changes[field] = v * factor
    try:
        return PAPER_DRAG.with_(**changes)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
