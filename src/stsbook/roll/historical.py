r"""A 1985-style integration of the roll equation: fixed-step RK4 in single precision.

How could the paper find the roll unstable at :math:`\Omega = 2` with divergent time
constants "on the order of months", whatever the mass ratio? Inside the :math:`\Omega = 2`
tongue the monodromy trace exceeds 2 by about :math:`10^{-12}` (at :math:`m_s/m_t = 2`,
:math:`A_0/l_c = 0.01`), far below the resolution of a single-precision computation
(:math:`2^{-23} \approx 1.2\times10^{-7}`). This module integrates the matrix equation
:math:`Z' = E(\tau)Z` of Eq. 24 from :math:`Z(0) = I` over one period
:math:`T = 2\pi/\Omega` exactly as a program of the time would: the classical fourth-order
Runge-Kutta method with :math:`N` equal steps, every operation (including
:math:`\sin\Omega\tau` and the accumulated time :math:`\tau \leftarrow \tau + h`) in a chosen
floating-point type, ``float32`` by default. The trace then decides stability (Eqs. 25-26)
and, where :math:`|\mathrm{tr}| > 2`, gives the largest multiplier and the e-folding time
the paper's Eq. 26 would report:

.. math:: |s| = \tfrac12\left(|\mathrm{tr}| + \sqrt{\mathrm{tr}^2 - 4}\right), \qquad
          \tau_e = \frac{T}{\ln|s|} \ \text{(radians of orbit)}, \qquad
          \text{orbits} = \frac{1}{\Omega\ln|s|} .

In ``float64`` the same code is an ordinary fourth-order integrator that converges to the
engine (:func:`stsbook.roll.floquet.floquet_roll`); the tests check its order against the
closed form at :math:`A_0 = 0`.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from stsbook import validation as _v
from stsbook.floquet import growth_from_trace
from stsbook.roll.equation import b0
from stsbook.roll.variants import check_variant

__all__ = ["rk4_monodromy", "apparent_e_folding_orbits", "HistoricalTrace", "historical_trace"]

_DTYPES = {"float32": np.float32, "float64": np.float64}


def _dtype(dtype):
    if isinstance(dtype, str) and dtype in _DTYPES:
        return _DTYPES[dtype]
    for t in _DTYPES.values():
        if dtype is t:
            return t
    raise ValueError(f"dtype must be one of {', '.join(_DTYPES)} (got {dtype!r})")


def rk4_monodromy(omega, mass_ratio, amplitude_ratio, *, steps, dtype="float32", variant="eq23-with-omega"):
    r"""Monodromy :math:`Z(T)` of Eq. 24 by fixed-step classical RK4 in a given precision.

    .. math:: Z' = \begin{pmatrix}0 & 1\\ -p(\tau) & 0\end{pmatrix} Z, \quad Z(0) = I, \quad
              p(\tau) = 4 - B_0\,\Omega\sin\Omega\tau \ (\text{Eq. 19}), \quad
              \text{or } 4 - B_0\sin\Omega\tau \ (\text{printed Eq. 23}),

    integrated over :math:`[0, 2\pi/\Omega]` in ``steps`` equal steps.

    Parameters
    ----------
    omega, mass_ratio : float or ndarray
        :math:`\Omega > 0` and :math:`m_s/m_t \ge 0`; broadcast together (one integration
        per element, all advanced together).
    amplitude_ratio : float
        :math:`A_0/l_c \in [0, 1)`.
    steps : int
        Number of equal RK4 steps per period (>= 1).
    dtype : {"float32", "float64"}
        Arithmetic of every operation.
    variant : {"eq23-with-omega", "printed-eq23"}
        Roll equation, as in :mod:`stsbook.roll.equation`.

    Returns
    -------
    ndarray, shape ``broadcast(omega, mass_ratio).shape + (2, 2)``
        The computed monodromy, its entries converted exactly to float64.
    """
    om = np.asarray(_v.check_omega(omega), dtype=float)
    mu = np.asarray(_v.check_mass_ratio(mass_ratio), dtype=float)
    amp = _v.check_amplitude(amplitude_ratio)
    if np.ndim(amp):
        raise ValueError("amplitude_ratio must be a scalar here")
    variant = check_variant(variant)
    n = int(_v.check_positive(steps, "steps", "RK4 steps per period"))
    if n != steps or n > 10_000_000:
        raise ValueError(f"steps (RK4 steps per period) must be an integer in [1, 10000000] (got {steps!r})")
    ft = _dtype(dtype)
    om, mu = np.broadcast_arrays(om, mu)
    shape = om.shape
    omf = om.reshape(-1).astype(ft)
    pump = b0(mu.reshape(-1), amp) * (om.reshape(-1) if variant == "eq23-with-omega" else 1.0)
    pump = pump.astype(ft)
    h = (2.0 * np.pi / om.reshape(-1)).astype(ft) / ft(n)
    half, two, four, sixth = ft(0.5), ft(2.0), ft(4.0), ft(1.0) / ft(6.0)
    # columns (y1, y2) of Z for both initial vectors: z[0] = first row, z[1] = second row
    z = np.zeros((2, 2, omf.size), dtype=ft)
    z[0, 0] = 1
    z[1, 1] = 1
    t = np.zeros(omf.size, dtype=ft)

    def f(t_, z_):
        p = four - pump * np.sin(omf * t_)
        return np.stack([z_[1], -p * z_[0]])

    hh = half * h
    for _ in range(n):
        k1 = f(t, z)
        k2 = f(t + hh, z + hh * k1)
        k3 = f(t + hh, z + hh * k2)
        k4 = f(t + h, z + h * k3)
        z = z + (h * sixth) * (k1 + two * k2 + two * k3 + k4)
        t = t + h
    Z = np.moveaxis(z, -1, 0).astype(np.float64)
    return Z.reshape(shape + (2, 2))


def apparent_e_folding_orbits(trace, omega):
    r"""E-folding time (orbits) that Eq. 26 assigns to a monodromy trace; ``nan`` where :math:`|\mathrm{tr}| \le 2`.

    .. math:: \text{orbits} = \frac{1}{\Omega\,\operatorname{arccosh}(|\mathrm{tr}|/2)} .

    Eq. 26 assumes :math:`\det Z(T) = 1`; it is applied to the trace as computed, as the
    paper's procedure would.

    Parameters
    ----------
    trace : float or array_like
        Monodromy trace :math:`\mathrm{tr}\,Z(T)`.
    omega : float or array_like
        :math:`\Omega > 0`, broadcast against ``trace``.

    Returns
    -------
    float or ndarray
        E-folding time in orbits; NaN where :math:`|\mathrm{tr}| \le 2`.
    """
    tr = np.asarray(trace, dtype=float)
    om = np.asarray(_v.check_omega(omega), dtype=float)
    excess = np.abs(tr) - 2.0
    with np.errstate(divide="ignore", invalid="ignore"):
        out = 1.0 / (om * growth_from_trace(np.where(excess > 0, excess, np.nan)))
    return out + 0.0


@dataclass(frozen=True)
class HistoricalTrace:
    r"""Sign of :math:`\mathrm{tr} - 2` from fixed-step RK4, over a range of step counts.

    Attributes
    ----------
    omega, amplitude_ratio : float
    mass_ratio : float or ndarray
        One mass ratio, or a 1-d array of them.
    variant, dtype : str
    steps : ndarray of int
        RK4 steps per period.
    trace_minus_2 : ndarray, shape ``mass_ratio.shape + steps.shape``
        :math:`\mathrm{tr}\,Z(T) - 2` as the integration in ``dtype`` computes it
        (the trace formed in that precision too).
    det_minus_1 : ndarray
        :math:`\det Z(T) - 1` of the same monodromy (0 for an exact integration).
    apparent_e_folding_orbits : ndarray
        What Eq. 26 makes of that trace (``nan`` where it says stable).
    """

    omega: float
    mass_ratio: object
    amplitude_ratio: float
    variant: str
    dtype: str
    steps: np.ndarray
    trace_minus_2: np.ndarray
    det_minus_1: np.ndarray
    apparent_e_folding_orbits: np.ndarray

    @property
    def says_unstable(self):
        """Per point: the trace exceeds 2 (the paper's Floquet case 1)."""
        return self.trace_minus_2 > 0

    def as_dict(self):
        """All fields JSON-ready: arrays as (nested) lists, NaN e-folding times as None.

        Returns
        -------
        dict
        """
        def clean(v):
            a = np.asarray(v, dtype=float)
            return np.where(np.isfinite(a), a, np.nan).tolist() if a.ndim else float(a)
        d = asdict(self)
        for k in ("mass_ratio", "trace_minus_2", "det_minus_1", "apparent_e_folding_orbits"):
            d[k] = clean(d[k])
        d["apparent_e_folding_orbits"] = _nan_to_none(d["apparent_e_folding_orbits"])
        d["steps"] = [int(n) for n in self.steps]
        return d


def _nan_to_none(x):
    if isinstance(x, list):
        return [_nan_to_none(v) for v in x]
    return None if x != x else x


def historical_trace(omega, mass_ratio, amplitude_ratio, *, steps, dtype="float32", variant="eq23-with-omega"):
    r"""Run :func:`rk4_monodromy` for each step count and collect :math:`\mathrm{tr} - 2` (see :class:`HistoricalTrace`).

    The trace is summed in the integration's own precision (``Z11 + Z22`` in ``dtype``), and
    2 is subtracted in that precision, as a program of the time would. ``mass_ratio`` may be
    a 1-d array (all mass ratios are integrated together).

    Parameters
    ----------
    omega : float
        :math:`\Omega > 0`.
    mass_ratio : float or 1-d array_like
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float
        :math:`A_0/l_c \in [0, 1)`.
    steps : sequence of int
        RK4 step counts per period to try (non-empty).
    dtype : {"float32", "float64"}
        Arithmetic of the integration and of the trace.
    variant : {"eq23-with-omega", "printed-eq23"}
        Roll equation, as in :mod:`stsbook.roll.equation`.

    Returns
    -------
    HistoricalTrace
        :math:`\mathrm{tr} - 2`, :math:`\det - 1` and the apparent e-folding time per mass ratio
        and step count.

    Raises
    ------
    ValueError
        If ``omega`` is not a scalar, ``mass_ratio`` has more than one dimension, or ``steps``
        is empty or not 1-d.
    """
    variant = check_variant(variant)
    if np.ndim(omega):
        raise ValueError("omega must be a scalar here")
    if np.ndim(mass_ratio) > 1:
        raise ValueError("mass_ratio must be a scalar or a 1-d array here")
    ft = _dtype(dtype)
    steps = np.asarray(steps)
    if steps.ndim != 1 or steps.size == 0:
        raise ValueError("steps must be a non-empty 1-d sequence of step counts")
    tm2, dm1 = [], []
    for n in steps:
        Z = rk4_monodromy(omega, mass_ratio, amplitude_ratio, steps=int(n), dtype=dtype,
                          variant=variant).astype(ft)
        tm2.append(((Z[..., 0, 0] + Z[..., 1, 1]) - ft(2)).astype(float))
        dm1.append(((Z[..., 0, 0] * Z[..., 1, 1] - Z[..., 0, 1] * Z[..., 1, 0]) - ft(1)).astype(float))
    tm2, dm1 = np.moveaxis(np.array(tm2), 0, -1), np.moveaxis(np.array(dm1), 0, -1)
    mu = float(mass_ratio) if np.ndim(mass_ratio) == 0 else np.asarray(mass_ratio, dtype=float)
    return HistoricalTrace(float(omega), mu, float(amplitude_ratio), variant, ft.__name__,
                           steps.astype(int), tm2, dm1, apparent_e_folding_orbits(tm2 + 2.0, omega))
