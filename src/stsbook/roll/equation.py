r"""The linear roll equation of the paper (Eqs. 19-23): B0, Mathieu parameters, the periodic stiffness.

With :math:`\tau = \omega_c t`, :math:`\Omega = \omega/\omega_c`,
:math:`\mu = m_s/m_t` and the amplitude ratio :math:`A = A_0/l_c`,
Eq. 19 without external torque reads

.. math::  \phi'' + \left[4 - B_0\,\Omega \sin\Omega\tau\right]\phi = 0,
           \qquad B_0 = \frac{6A}{\pi(3\mu + 1)} .

This is Eq. 23 with its factor :math:`\Omega` restored (``variant="eq23-with-omega"``, the
default): it is what Eqs. 19, 20 and 21 say. Eq. 23 as printed sets
:math:`p(\tau) = 4 - B_0 \sin\Omega\tau`, dropping the factor :math:`\Omega`;
that is kept as ``variant="printed-eq23"`` because it may be what produced
the paper's own numbers.

The substitution :math:`\xi = \Omega\tau/2 - \pi/4` gives Mathieu's equation
(Eqs. 21-22) with

.. math::  a = 16/\Omega^2, \qquad q = 2B_0/\Omega \quad (\text{printed: } q = 2B_0/\Omega^2).

One period of the coefficient is :math:`T = 2\pi/\Omega` in :math:`\tau`
(:math:`\pi` in :math:`\xi`), and the monodromy trace is invariant under
that change of variable. Instability tongues sit near :math:`a = n^2`,
i.e. :math:`\Omega = 4/n`; odd :math:`n` (including the principal tongue at
:math:`\Omega = 4`) have trace :math:`< -2`, even :math:`n` trace :math:`> 2`.

The Floquet analysis of this equation is :mod:`stsbook.roll.floquet`, its time histories
:mod:`stsbook.roll.simulation`.
"""
from __future__ import annotations

import numpy as np

from stsbook import validation as _v
from stsbook.roll.variants import check_variant, mathieu_q, pump_amplitude

__all__ = ["b0", "mathieu_parameters", "coefficient"]


def b0(mass_ratio, amplitude_ratio):
    r"""Parametric amplitude :math:`B_0` of the roll equation (Eq. 21).

    .. math::  B_0 = \frac{6\,A_0/l_c}{\pi\,(3 m_s/m_t + 1)}

    Parameters
    ----------
    mass_ratio : float or array_like
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float or array_like
        :math:`A_0/l_c \in [0, 1)`, broadcast against ``mass_ratio``.

    Returns
    -------
    float or ndarray

    Raises
    ------
    ValueError
        If a parameter is out of range (the message names it).
    """
    mu = _v.check_mass_ratio(mass_ratio)
    amp = _v.check_amplitude(amplitude_ratio)
    return _b0(mu, amp)


def _b0(mu, amp):
    """:func:`b0` for checked inputs."""
    with np.errstate(over="ignore"):   # 3 mu + 1 = inf for mu near 1e308: B0 -> 0, the right limit
        return 6.0 * np.asarray(amp) / (np.pi * (3.0 * np.asarray(mu) + 1.0)) + 0.0


def mathieu_parameters(omega, mass_ratio, amplitude_ratio, *, variant="eq23-with-omega"):
    r"""Mathieu parameters :math:`(a, q)` of the roll equation (Eqs. 21-22).

    .. math:: a = 16/\Omega^2, \qquad q = 2B_0/\Omega \ (\text{Eq. 23 with}\ \Omega), \quad 2B_0/\Omega^2 \ (\text{printed Eq. 23}).

    Parameters
    ----------
    omega, mass_ratio, amplitude_ratio : float or array_like
        :math:`\Omega`, :math:`m_s/m_t`, :math:`A_0/l_c` (broadcast together).
    variant : {"eq23-with-omega", "printed-eq23"}
        Which roll equation (:mod:`stsbook.roll.variants`).

    Returns
    -------
    (a, q) : tuple of float or ndarray
        Broadcast to a common shape.
    """
    om = np.asarray(_v.check_omega(omega))
    variant = check_variant(variant)
    return _mathieu_parameters(om, b0(mass_ratio, amplitude_ratio), variant)


def _mathieu_parameters(om, B, variant):
    r""":func:`mathieu_parameters` from checked :math:`\Omega` and :math:`B_0`."""
    a = 16.0 / om ** 2
    q = mathieu_q(B, om, variant=variant)
    return a + 0.0 * q, q + 0.0 * a


def coefficient(tau, omega, *, b0_value, variant="eq23-with-omega"):
    r"""The periodic stiffness :math:`p(\tau)` of :math:`\phi'' + p(\tau)\phi = 0` (Eqs. 19-20).

    .. math:: p(\tau) = 4 - B_0\,\Omega\sin\Omega\tau \quad (\text{printed Eq. 23: } 4 - B_0\sin\Omega\tau)

    Parameters
    ----------
    tau : float or ndarray
        Orbital angle :math:`\tau = \omega_c t`.
    omega : float
        :math:`\Omega`.
    b0_value : float
        :math:`B_0` (:func:`b0`).
    variant : {"eq23-with-omega", "printed-eq23"}

    Returns
    -------
    float or ndarray

    Notes
    -----
    An inner kernel, called once per step by the integrators' right-hand sides: it trusts its
    callers (which check their inputs with :mod:`stsbook.validation`) and checks only the name of
    the variant (:func:`~stsbook.roll.variants.check_variant`, which maps a deprecated spelling).
    """
    variant = check_variant(variant)
    return 4.0 - pump_amplitude(b0_value, omega, variant=variant) * np.sin(omega * tau)
