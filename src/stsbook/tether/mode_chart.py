r"""The roll chart of Fig. 2 with the tether's natural-frequency curves on top.

Where do the tether's own frequencies fall among the roll tongues? :func:`modes_on_chart`
computes the chart of the paper's Fig. 2 (:func:`stsbook.roll.chart.stability_chart` with extra
columns across each tongue, exact edges from :func:`stsbook.roll.tongues.tongue_curves`), a zoom
on the gap between the principal tongue and the first flexible mode, and the natural frequencies
:math:`\Omega_k(m_s/m_t)` of :func:`stsbook.tether.mode_frequencies.natural_frequencies` in and
out of plane (:class:`ModesOnChart`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stsbook import validation as _v
from stsbook.results import Result
from stsbook.roll.chart import MAX_CHART_SIDE, Chart, stability_chart
from stsbook.roll.tongues import tongue_curves
from stsbook.roll.variants import check_variant
from stsbook.tether.mode_frequencies import natural_frequencies
from stsbook.tether.transverse_galerkin import MAX_COUNT

__all__ = ["ModesOnChart", "modes_on_chart", "PLANES"]

#: planes of the mode curves, in drawing order
PLANES = ("in_plane", "out_of_plane")


@dataclass(frozen=True)
class ModesOnChart(Result):
    r"""A Fig. 2 chart and its zoom, with the tether's natural-frequency curves.

    Attributes
    ----------
    amplitude_ratio : float
        :math:`A_0/l_c` of both charts.
    variant : str
        Roll equation (:mod:`stsbook.roll.variants`).
    omega_range, mass_ratio_range : (float, float)
        Extent of the whole chart.
    zoom : (float, float, float, float)
        ``(omega_lo, omega_hi, mu_lo, mu_hi)`` of the zoom.
    chart : Chart
        The whole chart: uniform columns plus 30 across each tongue.
    edge_mass_ratios : ndarray (curve_points,)
        Mass ratios of the tongue edges of the whole chart.
    edges : dict
        ``{order: (omega_low, omega_high)}`` over ``edge_mass_ratios``.
    mode_mass_ratios : ndarray
        Mass ratios of the mode curves of the whole chart: ``edge_mass_ratios`` and 16 more over
        the first 0.3 of the range, where the curves bend.
    frequencies : dict
        ``{plane: ndarray (len(mode_mass_ratios), count)}``, :math:`\Omega_k` for
        :math:`k = 1..` ``count``.
    zoom_chart : Chart
        The zoom: uniform columns plus 40 across the principal tongue.
    zoom_edge_mass_ratios : ndarray (curve_points,)
        Mass ratios of the zoom's principal-tongue edges and mode curves.
    zoom_edges : dict
        ``{1: (omega_low, omega_high)}`` over ``zoom_edge_mass_ratios``.
    zoom_frequencies : dict
        ``{plane: ndarray (curve_points, 2)}``, :math:`\Omega_1, \Omega_2` over
        ``zoom_edge_mass_ratios``.
    """

    amplitude_ratio: float
    variant: str
    omega_range: tuple
    mass_ratio_range: tuple
    zoom: tuple
    chart: Chart
    edge_mass_ratios: np.ndarray
    edges: dict
    mode_mass_ratios: np.ndarray
    frequencies: dict
    zoom_chart: Chart
    zoom_edge_mass_ratios: np.ndarray
    zoom_edges: dict
    zoom_frequencies: dict

    _json_series = ("edge_mass_ratios", "edges", "mode_mass_ratios", "frequencies",
                    "zoom_edge_mass_ratios", "zoom_edges", "zoom_frequencies")


def _pair(lo, hi, name, check):
    lo, hi = check(lo, name=name), check(hi, name=name)
    if np.ndim(lo) or np.ndim(hi) or not lo < hi:
        raise ValueError(f"{name} must be two numbers, low < high (got {(lo, hi)!r})")
    return lo, hi


def _unpack(value, size, name):
    try:
        values = tuple(value)
    except TypeError:
        raise ValueError(f"{name} must be {size} numbers (got {value!r})") from None
    if len(values) != size:
        raise ValueError(f"{name} must be {size} numbers (got {value!r})")
    return values


def modes_on_chart(amplitude_ratio, *, variant="eq23-with-omega", omega_range=(0.75, 10.0),
                   mass_ratio_range=(0.0, 3.0), n=160, orders=(1, 2, 3), count=4, curve_points=31,
                   zoom=(3.8, 4.6, 0.0, 0.5)):
    r"""The Fig. 2 chart at fixed :math:`A_0/l_c`, its zoom, and the natural-frequency curves.

    Parameters
    ----------
    amplitude_ratio : float
        :math:`A_0/l_c` of the charts.
    variant : {"eq23-with-omega", "printed-eq23"}
        Roll equation of the tongues (:mod:`stsbook.roll.variants`).
    omega_range, mass_ratio_range : (float, float)
        Extent of the whole chart in :math:`\Omega` and :math:`m_s/m_t`.
    n : int
        Grid points per axis and chart (plus extra columns across the tongues; 2 to
        :data:`stsbook.roll.chart.MAX_CHART_SIDE`).
    orders : sequence of int
        Tongue orders whose edges are solved.
    count : int
        Modes computed on the whole chart (1 to :data:`stsbook.tether.transverse_galerkin.MAX_COUNT`).
    curve_points : int
        Mass ratios at which tongue edges and mode curves are solved (2 to
        :data:`stsbook.roll.chart.MAX_CHART_SIDE`).
    zoom : (float, float, float, float)
        ``(omega_lo, omega_hi, mu_lo, mu_hi)`` of the zoom.

    Returns
    -------
    ModesOnChart

    Raises
    ------
    ValueError
        For an amplitude ratio, a range, a grid size, an order or a count out of range, or an
        unknown ``variant``.
    """
    amp = _v.check_amplitude(amplitude_ratio)
    variant = check_variant(variant)
    omega_range = _pair(*_unpack(omega_range, 2, "omega_range"), "omega_range", _v.check_omega)
    mass_ratio_range = _pair(*_unpack(mass_ratio_range, 2, "mass_ratio_range"), "mass_ratio_range",
                             _v.check_mass_ratio)
    z = _unpack(zoom, 4, "zoom")
    zoom = _pair(z[0], z[1], "zoom", _v.check_omega) + _pair(z[2], z[3], "zoom", _v.check_mass_ratio)
    n = _v.check_order(n, "n", 2, MAX_CHART_SIDE)
    count = _v.check_order(count, "count", 1, MAX_COUNT)
    curve_points = _v.check_order(curve_points, "curve_points", 2, MAX_CHART_SIDE)

    mus = np.linspace(*mass_ratio_range, n)
    curve_mu = np.linspace(*mass_ratio_range, curve_points)
    curves = tongue_curves(orders, curve_mu, amp, variant=variant)
    cols = [np.linspace(*omega_range, n)]
    for k in orders:  # extra columns across each tongue so that it shows at its true width
        lo, hi = curves[k]
        w = np.max(hi - lo)
        cols.append(np.linspace(np.min(lo) - 0.2 * w, np.max(hi) + 0.2 * w, 30))
    om = np.unique(np.concatenate(cols))
    om = om[(om >= omega_range[0]) & (om <= omega_range[1])]
    chart = stability_chart(om, mass_ratio=mus, amplitude_ratio=amp, variant=variant)
    zmu = np.linspace(zoom[2], zoom[3], n)
    zcurve_mu = np.linspace(zoom[2], zoom[3], curve_points)
    zcurves = tongue_curves((1,), zcurve_mu, amp, variant=variant)
    lo, hi = zcurves[1]
    zom = np.unique(np.concatenate([np.linspace(zoom[0], zoom[1], n),
                                    np.linspace(np.min(lo), np.max(hi), 40)]))
    zchart = stability_chart(zom, mass_ratio=zmu, amplitude_ratio=amp, variant=variant)
    mode_mu = np.unique(np.concatenate([curve_mu, np.linspace(mass_ratio_range[0],
                                                              mass_ratio_range[0] + 0.3, 16)]))
    freqs = {plane: natural_frequencies(mode_mu, count=count, plane=plane, tol=1e-9)
             for plane in PLANES}
    zfreqs = {plane: natural_frequencies(zcurve_mu, count=2, plane=plane, tol=1e-9)
              for plane in PLANES}
    return ModesOnChart(amp, variant, omega_range, mass_ratio_range, zoom, chart, curve_mu, curves,
                        mode_mu, freqs, zchart, zcurve_mu, zcurves, zfreqs)
