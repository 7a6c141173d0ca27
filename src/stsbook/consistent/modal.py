r"""First moments of the true tether modes, and the pumping they would give (hypothesis H4).

Eq. 19's pumping coefficient comes from the first moment of the wave,
:math:`B_0 = 2a\,s/(\mu + 1/3)` with :math:`s = \int x q\,dm/(A_0 m_t l_c^2)`: :math:`1/\pi` for
the paper's :math:`\sin(\pi x/l_c)` (Eq. 20). The in-plane transverse modes of the tether under
gravity-gradient tension (:mod:`stsbook.tether.mode_frequencies`) solve a Sturm-Liouville problem whose
first eigenfunction is the rigid pitch mode :math:`Y_1 = x/l` (eigenvalue :math:`\Omega^2 = 3`).
Eigenfunctions of distinct eigenvalues are orthogonal in the problem's mass inner product,
tether plus subsatellite,

.. math:: \int_0^1 s\,Y_k(s)\,ds + \mu\,Y_k(1) = 0 \qquad (k \ge 2),

so a true flexible mode has **no** first moment once the subsatellite's own displacement is
counted, and its :math:`B_0` vanishes. Counting only the tether (as if the subsatellite stayed on
the line, as the paper's model has it) leaves a nonzero value. The mode's transverse momentum
:math:`p = \int_0^1 Y_k\,ds + \mu Y_k(1)` does not vanish: it still forces the length through the
Coriolis force, and the consistent roll equation is pumped through that length channel only
(:func:`stsbook.consistent.roll.pumping` with ``wave=(p, 0)``), at the mode's own frequency.

Shapes are normalised to :math:`\max|Y_k| = 1` on the tether, so :math:`a = A_0/l_c` is the
largest tether displacement, as for the sine.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stsbook import validation as _v
from stsbook.consistent import response as _resp
from stsbook.consistent import roll as _cr
from stsbook.tether import mode_frequencies as _modes

__all__ = ["ModeMoments", "mode_moments", "mode_table", "sine_moments"]

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(200)
_S = 0.5 * (_NODES + 1.0)
_W = 0.5 * _WEIGHTS


def sine_moments():
    r"""Momentum and first moment of :math:`\sin(\pi s)` by the quadrature used for the modes.

    A check of the quadrature against :data:`stsbook.consistent.response.SINE_MOMENTS`.

    Returns
    -------
    p, s : float
        :math:`\int_0^1 \sin\pi s\,ds = 2/\pi` and :math:`\int_0^1 s\sin\pi s\,ds = 1/\pi`
        (units :math:`m_t l_c` and :math:`m_t l_c^2` per unit amplitude).
    """
    y = np.sin(np.pi * _S)
    return float(_W @ y), float(_W @ (_S * y))


@dataclass(frozen=True)
class ModeMoments:
    r"""Moments of one in-plane mode and the pumping coefficients they imply.

    Attributes
    ----------
    mass_ratio : float
        :math:`\mu = m_s/m_t`.
    mode : int
        Mode number (1 is the rigid pitch mode; 2 the first flexible mode, the analogue of the sine).
    omega : float
        Its frequency :math:`\Omega_k`.
    first_moment_tether, first_moment_subsatellite, first_moment : float
        :math:`\int_0^1 sY_k\,ds`, :math:`\mu Y_k(1)` and their sum (zero for :math:`k \ge 2`).
    momentum : float
        :math:`p = \int_0^1 Y_k\,ds + \mu Y_k(1)`.
    b0_per_amplitude : float
        :math:`B_0/a = 2s/(\mu + 1/3)` with the total first moment.
    b0_tether_only_per_amplitude : float
        The same with the tether's part only (subsatellite held on the line).
    sine_b0_per_amplitude : float
        Eq. 20's value for :math:`\sin(\pi x/l_c)`, :math:`2/(\pi(\mu + 1/3))`.
    consistent_pumping_per_amplitude : dict
        :math:`B_{\rm eff}/a` of the consistent roll equation at :math:`\Omega_k` for each law
        ("ref4", "rupp", "none") and at constant length ("constant"); empty for the rigid mode.
    """

    mass_ratio: float
    mode: int
    omega: float
    first_moment_tether: float
    first_moment_subsatellite: float
    first_moment: float
    momentum: float
    b0_per_amplitude: float
    b0_tether_only_per_amplitude: float
    sine_b0_per_amplitude: float
    consistent_pumping_per_amplitude: dict

    def as_dict(self):
        """The fields (JSON-ready).

        Returns
        -------
        dict
        """
        return dict(self.__dict__)


def mode_moments(mass_ratio, *, count=4, amplitude_ratio=1e-3):
    r"""Moments of the first ``count`` in-plane tether modes at one mass ratio, and their pumping.

    Shapes from :func:`stsbook.tether.mode_frequencies.tether_modes`, normalised to :math:`\max|Y_k| = 1`;
    moments by 200-point Gauss-Legendre quadrature. The pumping coefficients are the consistent
    model's (:func:`stsbook.consistent.roll.pumping` with ``wave=(p, s)``), first order in
    :math:`A_0`, so :math:`B_{\rm eff}/a` does not depend on ``amplitude_ratio``.

    Parameters
    ----------
    mass_ratio : float
        :math:`\mu = m_s/m_t` in :math:`[0, 10^6]`.
    count : int
        Number of modes, 1 to 50 (mode 1 is the rigid pitch mode).
    amplitude_ratio : float
        :math:`A_0/l_c` at which the pumping is evaluated, in (0, 1).

    Returns
    -------
    list of ModeMoments
        One per mode, mode 1 first.

    Raises
    ------
    ValueError
        For a mass ratio or count out of range, or an amplitude outside (0, 1).
    """
    amplitude_ratio = _v.check_amplitude(_v.check_scalar(amplitude_ratio, "amplitude_ratio"), positive=True)
    tm = _modes.tether_modes(mass_ratio, count=count, plane="in_plane")
    mu = float(tm.mass_ratio)
    Y = tm.shape(_S)
    end = tm.shape(np.array([1.0]))[:, 0]
    inertia = mu + 1.0 / 3.0
    rows = []
    for k in range(tm.count):
        s_t = float(_W @ (_S * Y[k]))
        s_s = mu * float(end[k])
        p = float(_W @ Y[k]) + mu * float(end[k])
        s1 = s_t + s_s
        pump = {}
        if k > 0:
            wave = (p, s1)
            for law in ("ref4", "rupp", "none"):
                pump[law] = _cr.pumping(tm.omega[k], mu, amplitude_ratio, law=law, wave=wave)[0] / amplitude_ratio
            pump["constant"] = _cr.pumping(tm.omega[k], mu, amplitude_ratio, length="constant",
                                           wave=wave)[0] / amplitude_ratio
        rows.append(ModeMoments(mu, k + 1, float(tm.omega[k]), s_t, s_s, s1, p,
                                2.0 * s1 / inertia, 2.0 * s_t / inertia,
                                2.0 / (np.pi * inertia), pump))
    return rows


def mode_table(mass_ratios=(0.0, 0.01, 0.1, 1.0, 2.0, 10.0), *, count=3, amplitude_ratio=1e-3):
    """:func:`mode_moments` for several mass ratios, flexible modes only (mode >= 2).

    Parameters
    ----------
    mass_ratios : sequence of float
        :math:`m_s/m_t` values.
    count : int
        Modes per mass ratio, rigid one included (so ``count - 1`` flexible ones).
    amplitude_ratio : float
        :math:`A_0/l_c` of the pumping evaluation.

    Returns
    -------
    list of ModeMoments
        By mass ratio, then mode.
    """
    return [r for mu in mass_ratios for r in mode_moments(mu, count=count, amplitude_ratio=amplitude_ratio)
            if r.mode >= 2]


# the sine's moments agree with the module constants (checked in the tests)
assert np.allclose(sine_moments(), _resp.SINE_MOMENTS, rtol=1e-13)
