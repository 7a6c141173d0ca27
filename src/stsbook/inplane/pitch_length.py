r"""The linear pitch-length equations (corrected Eqs. 17-18) as the system :math:`x' = E(\tau)x + g(\tau)`.

The equations
-------------
Linearising the length and pitch equations (Eqs. 12, 15) about the local
vertical, with :math:`\tau = \omega_c t`, :math:`\epsilon = (l - l_c)/l_c`,
:math:`\Omega = \omega/\omega_c`, :math:`a = A_0/l_c`, :math:`\mu = m_s/m_t`,
:math:`s = \sin\Omega\tau`, :math:`c = \cos\Omega\tau`, gives (our corrected
Eqs. 17-18)

.. math::

    \epsilon'' + m_1^*(2\theta' - 3\epsilon)
      + \alpha_l\Big[\tfrac{4\Omega}{\pi}(1 - \epsilon - \theta')\,s
      + \tfrac{2}{\pi}(\theta'' - 3\theta)\,c\Big] &= u, \\
    \theta'' + 3\theta - m_2^*\epsilon'
      + \alpha_p\Big[-\tfrac{4\Omega}{\pi}\epsilon'\,s
      + \tfrac{1}{\pi}(4\epsilon'' + 3\epsilon - 3)\,c\Big] &= 0,

with :math:`\alpha_l = a\,m_t/(m_s + m_t) = a/(\mu + 1)`,
:math:`\alpha_p = a\,m_t/(m_s + m_t/3) = a/(\mu + 1/3)`, :math:`m_{1,2}^*` of
:func:`stsbook.inplane.control.mass_coefficients`, and :math:`u` the tension-law
input of :mod:`stsbook.inplane.control`. They were re-derived (sympy) from the
paper's model: Eq. 11 displacement on a uniform tether of mass :math:`m_t`
spread over :math:`l`, elements paid out at :math:`\dot l` so that the
transverse velocity is the convective derivative
:math:`\partial_t q + \dot l\,\partial_x q`, the elastic force
:math:`L(q)/\rho = -\omega^2 q` cancelling :math:`\partial_t^2 q`, the
subsatellite on the undeformed line, and the gravity-gradient matrix computed
from the Euler sequence of Fig. 1. They agree term by term with
:func:`stsbook.model.linearization.linearize` of the paper's model
(``newton_euler(PAPER)``, tested): this module is the paper's model. With internal forces that
cancel (the derivation's default) the pure pitch forcing is
:math:`(3 - \Omega^2)/\pi` instead of :math:`3/\pi` and the :math:`3\epsilon\cos/\pi` term becomes
:math:`-(\Omega^2 - 3)\epsilon\cos/\pi`; see :mod:`stsbook.consistent`. Differences from the printed
equations:

* Eq. 17: the prefactor of the :math:`A_0` bracket is :math:`m_t/(m_s+m_t)`, not
  :math:`m_2^*`; the second term carries :math:`\cos\Omega\tau` (dropped in print);
  the gravity-gradient term is :math:`\theta'' - 3\theta`, not :math:`3\theta + \theta''`
  (the transverse displacement of a pitched tether has a radial component, and the
  extra pull :math:`3\omega_c^2\theta q` along :math:`\hat i` enters with a minus sign on
  the inertial side; the printed :math:`+\omega_c^2 M_{13}` in Eq. 13 has the wrong sign).
* Eq. 18: the :math:`\epsilon'\sin` term is :math:`4\Omega/\pi` (print: :math:`4\Omega`,
  the :math:`1/\pi` survives in Eq. 15), and there is a term :math:`3\epsilon\cos/\pi`
  from the density :math:`m_t/l` (the same density that produces the
  :math:`-\epsilon` of the printed Eq. 17).

Parametric terms and forcing
----------------------------
Write the system as :math:`\mathbf M(\tau)\,(\epsilon'', \theta'')^T =
\mathbf K(\tau)\,x + \mathbf f(\tau)` with :math:`x = (\epsilon, \epsilon', \theta, \theta')`.
The periodic parts of the mass matrix :math:`\mathbf M = I + O(a)` (inertia
coupling :math:`\theta''c`, :math:`\epsilon''c`) and of the stiffness
:math:`\mathbf K` multiply the state: they are **parametric** and decide
stability through the monodromy of :math:`x' = E(\tau)x`. The two terms
:math:`\mathbf f = (-\tfrac{4\Omega}{\pi}\alpha_l s,\ \tfrac{3}{\pi}\alpha_p c)` (the Coriolis
force of the vibrating tether and the gravity-gradient torque of its displaced
mass) are **pure forcing**: they drive a periodic response
(:func:`stsbook.inplane.forced.forced_response`) but do not affect stability. :math:`\mathbf M` is
inverted exactly, so :math:`E(\tau)` contains :math:`O(a^2)` terms beyond the
model's accuracy; they are tiny for :math:`a \le 0.2`.

Built on this module: the 4x4 Floquet analysis the paper recommends
(:mod:`stsbook.inplane.floquet`), the periodic forced response (:mod:`stsbook.inplane.forced`)
and vectorised stability charts and critical amplitudes (:mod:`stsbook.inplane.chart`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stsbook import validation as _v
from stsbook.inplane.control import mass_coefficients, resolve_law, rigid_matrices
from stsbook.results import Result

__all__ = ["InplaneCoefficients", "coefficients", "system", "matrix", "forcing",
           "constant_matrix", "first_order_matrices", "max_amplitude", "check_mass_matrix"]

_FOUR_PI = 4.0 / np.pi


@dataclass(frozen=True)
class InplaneCoefficients(Result):
    r"""Coefficients of the linear in-plane equations (corrected Eqs. 17-18) at one :math:`(\mu, a)`.

    Attributes
    ----------
    mass_ratio, amplitude_ratio : float
        :math:`\mu = m_s/m_t` and :math:`a = A_0/l_c`.
    m1, m2 : float
        :math:`m_1^*, m_2^*` (:func:`stsbook.inplane.control.mass_coefficients`).
    alpha_length, alpha_pitch : float
        :math:`\alpha_l = a/(\mu+1)` and :math:`\alpha_p = a/(\mu + 1/3)`, the prefactors of the
        :math:`A_0` brackets of the length and pitch equations.
    """

    mass_ratio: float
    amplitude_ratio: float
    m1: float
    m2: float
    alpha_length: float
    alpha_pitch: float


def coefficients(mass_ratio, amplitude_ratio):
    r"""The coefficients of Eqs. 17-18 at one point, with the inputs checked.

    Parameters
    ----------
    mass_ratio : float
        :math:`m_s/m_t \ge 0` (a scalar).
    amplitude_ratio : float
        :math:`A_0/l_c`, below :func:`max_amplitude` (a scalar).

    Returns
    -------
    InplaneCoefficients

    Raises
    ------
    ValueError
        If a parameter is out of range or not a scalar, or the mass matrix would be singular.
    """
    mu = _v.check_mass_ratio(mass_ratio)
    a = _v.check_amplitude(amplitude_ratio)
    if np.ndim(mu) or np.ndim(a):
        raise ValueError("mass_ratio and amplitude_ratio must be scalars here")
    m1, m2 = mass_coefficients(mu)
    check_mass_matrix(mu, a)
    return InplaneCoefficients(mu, a, m1, m2, a / (mu + 1.0), a / (mu + 1.0 / 3.0))


def max_amplitude(mass_ratio):
    r"""Largest :math:`A_0/l_c` for which the mass matrix :math:`\mathbf M(\tau)` stays invertible.

    :math:`\det\mathbf M = 1 - \tfrac{8}{\pi^2}\alpha_l\alpha_p\cos^2\Omega\tau > 0` for all
    :math:`\tau` requires :math:`a < \pi\sqrt{(\mu+1)(\mu+1/3)/8}` (0.641 at :math:`\mu = 0`);
    near that bound the first-order model is meaningless anyway.

    Parameters
    ----------
    mass_ratio : float or array_like
        :math:`\mu = m_s/m_t \ge 0`.

    Returns
    -------
    float or ndarray
        :math:`\pi\sqrt{(\mu+1)(\mu+1/3)/8}`.
    """
    mu = np.asarray(_v.check_mass_ratio(mass_ratio))
    return np.pi * np.sqrt((mu + 1.0) * (mu + 1.0 / 3.0) / 8.0)


def check_mass_matrix(mass_ratio, amplitude_ratio):
    r"""Refuse an amplitude that makes the periodic mass matrix singular (0.1 % margin).

    Parameters
    ----------
    mass_ratio : float or array_like
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float or array_like
        :math:`A_0/l_c`, broadcast against ``mass_ratio``.

    Raises
    ------
    ValueError
        If ``amplitude_ratio >= 0.999 max_amplitude(mass_ratio)`` anywhere.
    """
    amax = max_amplitude(mass_ratio)
    if np.any(np.asarray(amplitude_ratio) >= 0.999 * amax):
        lim = float(np.min(amax))
        raise ValueError(f"amplitude_ratio (A0/lc) must be below {0.999 * lim:.4g} at this mass ratio "
                         f"(the in-plane mass matrix becomes singular); got {amplitude_ratio!r}")


def system(tau, omega, *, cf, gains):
    r"""Parametric matrix :math:`E(\tau)` and forcing :math:`g(\tau)`, broadcast over points.

    Parameters
    ----------
    tau, omega : array_like (P,) or scalars
        Orbital angle and frequency ratio, one per point.
    cf : InplaneCoefficients or tuple of arrays ``(m1, m2, alpha_length, alpha_pitch)``
    gains : array_like (..., 4)
        :math:`(k_1, k_2, k_3, k_4)` per point.

    Returns
    -------
    E : ndarray (P, 4, 4)
    g : ndarray (P, 4)
    """
    if isinstance(cf, InplaneCoefficients):
        m1, m2, al, ap = cf.m1, cf.m2, cf.alpha_length, cf.alpha_pitch
    else:
        m1, m2, al, ap = cf
    tau, omega, m1, m2, al, ap = np.broadcast_arrays(*(np.atleast_1d(np.asarray(v, float))
                                                       for v in (tau, omega, m1, m2, al, ap)))
    k = np.broadcast_to(np.asarray(gains, float), tau.shape + (4,))
    s, c = np.sin(omega * tau), np.cos(omega * tau)
    P = tau.shape[0]
    # mass matrix [[1, b12], [b21, 1]]
    b12 = al * (2.0 / np.pi) * c
    b21 = ap * _FOUR_PI * c
    det = 1.0 - b12 * b21
    # stiffness rows on (eps, eps', theta, theta') and forcing
    K = np.zeros((P, 2, 4))
    K[:, 0, 0] = 3.0 * m1 - k[:, 0] + al * _FOUR_PI * omega * s
    K[:, 0, 1] = -k[:, 1]
    K[:, 0, 2] = -k[:, 2] + al * (6.0 / np.pi) * c
    K[:, 0, 3] = -2.0 * m1 - k[:, 3] + al * _FOUR_PI * omega * s
    K[:, 1, 0] = -ap * (3.0 / np.pi) * c
    K[:, 1, 1] = m2 + ap * _FOUR_PI * omega * s
    K[:, 1, 2] = -3.0
    f = np.stack([-al * _FOUR_PI * omega * s, ap * (3.0 / np.pi) * c], axis=-1)
    # solve the 2x2 mass matrix
    row_l = (K[:, 0] - b12[:, None] * K[:, 1]) / det[:, None]
    row_p = (K[:, 1] - b21[:, None] * K[:, 0]) / det[:, None]
    fl = (f[:, 0] - b12 * f[:, 1]) / det
    fp = (f[:, 1] - b21 * f[:, 0]) / det
    E = np.zeros((P, 4, 4))
    E[:, 0, 1] = 1.0
    E[:, 1] = row_l
    E[:, 2, 3] = 1.0
    E[:, 3] = row_p
    g = np.zeros((P, 4))
    g[:, 1] = fl
    g[:, 3] = fp
    return E, g


def _point_setup(omega, mass_ratio, amplitude_ratio, law):
    omega = _v.check_omega(omega)
    if np.ndim(omega):
        raise ValueError("omega must be a scalar here (use inplane_chart for grids)")
    cf = coefficients(mass_ratio, amplitude_ratio)
    return omega, cf, resolve_law(law, cf.mass_ratio)


def matrix(tau, omega, mass_ratio, amplitude_ratio, *, law="ref4"):
    r"""The 4x4 parametric matrix :math:`E(\tau)` at one point (state :math:`(\epsilon,\epsilon',\theta,\theta')`).

    Parameters
    ----------
    tau : float
        Orbital angle :math:`\tau = \omega_c t`.
    omega : float
        :math:`\Omega = \omega/\omega_c > 0`.
    mass_ratio : float
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float
        :math:`A_0/l_c`, below :func:`max_amplitude`.
    law : TensionLaw, {"ref4", "rupp", "none"} or four gains
        Tension control law (:func:`stsbook.inplane.control.resolve_law`; named laws take their default gains at this
        mass ratio).

    Returns
    -------
    ndarray, shape (4, 4)
        :math:`E(\tau)` of :math:`x' = E(\tau)x + g(\tau)` (:func:`system`), closed loop.

    Raises
    ------
    ValueError
        If a parameter is out of range (the message names it).
    """
    tau = _v.check_finite(tau, "tau", "orbital angle, rad")
    omega, cf, law = _point_setup(omega, mass_ratio, amplitude_ratio, law)
    return system(tau, omega, cf=cf, gains=law.gains)[0][0]


def forcing(tau, omega, mass_ratio, amplitude_ratio, *, law="ref4"):
    r"""The forcing vector :math:`g(\tau)` of :math:`x' = E(\tau)x + g(\tau)` at one point.

    Parameters
    ----------
    tau : float
        Orbital angle :math:`\tau = \omega_c t`.
    omega : float
        :math:`\Omega = \omega/\omega_c > 0`.
    mass_ratio : float
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float
        :math:`A_0/l_c`, below :func:`max_amplitude`.
    law : TensionLaw, {"ref4", "rupp", "none"} or four gains
        Tension control law (:func:`stsbook.inplane.control.resolve_law`; named laws take their default gains at this
        mass ratio).

    Returns
    -------
    ndarray, shape (4,)
        :math:`g(\tau) = (0, g_\epsilon, 0, g_\theta)`: the Coriolis force and gravity-gradient
        torque of the vibrating tether after the mass matrix is solved.

    Raises
    ------
    ValueError
        If a parameter is out of range (the message names it).
    """
    tau = _v.check_finite(tau, "tau", "orbital angle, rad")
    omega, cf, law = _point_setup(omega, mass_ratio, amplitude_ratio, law)
    return system(tau, omega, cf=cf, gains=law.gains)[1][0]


def constant_matrix(mass_ratio, *, law="ref4"):
    r"""Closed-loop constant-coefficient matrix :math:`E` at :math:`A_0 = 0`: :math:`A - BK`.

    Parameters
    ----------
    mass_ratio : float
        :math:`m_s/m_t \ge 0`.
    law : TensionLaw, {"ref4", "rupp", "none"} or four gains
        Tension control law (:func:`~stsbook.inplane.control.resolve_law`).

    Returns
    -------
    ndarray, shape (4, 4)
        :math:`A - BK` of :func:`stsbook.inplane.control.rigid_matrices`.
    """
    mu = _v.check_mass_ratio(mass_ratio)
    law = resolve_law(law, mu)
    A, B = rigid_matrices(mu)
    return A - B @ law.gains[None, :]


def first_order_matrices(omega, mass_ratio, amplitude_ratio, *, law="ref4"):
    r"""Split :math:`E(\tau) = E_0 + B_c\cos\Omega\tau + B_s\sin\Omega\tau + O(a^2)`.

    Used by the perturbation theory (:func:`stsbook.inplane.resonances.averaged_growth`).

    Parameters
    ----------
    omega : float
        :math:`\Omega = \omega/\omega_c > 0`.
    mass_ratio : float
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float
        :math:`A_0/l_c`, below :func:`max_amplitude`.
    law : TensionLaw, {"ref4", "rupp", "none"} or four gains
        Tension control law (:func:`stsbook.inplane.control.resolve_law`; named laws take their default gains at this
        mass ratio).

    Returns
    -------
    (E0, Bc, Bs) : tuple of ndarray, shape (4, 4)
        :math:`E_0 = A - BK` and the first-order harmonic parts; :math:`B_c, B_s` are linear in
        :math:`a` (the periodic mass matrix :math:`I + M_1\cos\Omega\tau` contributes
        :math:`-M_1` times the acceleration rows of :math:`E_0` to :math:`B_c`).

    Raises
    ------
    ValueError
        If a parameter is out of range (the message names it).
    """
    omega, cf, law = _point_setup(omega, mass_ratio, amplitude_ratio, law)
    E0 = constant_matrix(cf.mass_ratio, law=law)
    al, ap = cf.alpha_length, cf.alpha_pitch
    # K1 - M1 K0 with M = I + M1 c, K = K0 + K1(s, c)
    K0 = E0[[1, 3]]
    Kc = np.zeros((2, 4))
    Ks = np.zeros((2, 4))
    Kc[0, 2] = al * 6.0 / np.pi
    Kc[1, 0] = -ap * 3.0 / np.pi
    Ks[0, 0] = Ks[0, 3] = al * _FOUR_PI * omega
    Ks[1, 1] = ap * _FOUR_PI * omega
    M1 = np.array([[0.0, al * 2.0 / np.pi], [ap * _FOUR_PI, 0.0]])
    Bc = np.zeros((4, 4))
    Bs = np.zeros((4, 4))
    Bc[[1, 3]] = Kc - M1 @ K0
    Bs[[1, 3]] = Ks
    return E0, Bc, Bs
