r"""How the in-plane response to the tether vibration feeds back into the roll equation.

The paper linearizes Eqs. 12, 15 and 16 treating :math:`\epsilon, \theta, \phi` as
independent small quantities and keeping products of :math:`A_0` with one of them
(Eqs. 17-19). But Eqs. 17 and 18 also contain *pure forcing* terms of order :math:`A_0`
(:math:`\tfrac4\pi m_2^*\Omega\sin\Omega\tau` and :math:`-\tfrac3\pi\cos\Omega\tau`), so the
in-plane motion is itself of order :math:`A_0`, and products like :math:`\theta'\phi` are of
the same order as the :math:`B_0` term the paper keeps. Expanding the derived roll equation
(:mod:`stsbook.model.derivation`) to first order in :math:`\phi` and in the in-plane state gives

.. math:: \phi'' + \frac{2m_s + m_t}{m_s + m_t/3}\,\epsilon'\,\phi'
          + \left[4 - 2\theta' - B_0\Omega\sin\Omega\tau\right]\phi = 0 ,

whose :math:`\epsilon'` and :math:`\theta'` are the periodic in-plane response (which depends
on the tension law, and on the elastic choice: the consistent model, the default, or the
paper's; see :mod:`stsbook.consistent` for the full theory). :func:`coupled_roll_floquet` evaluates it with the linear forced
response; :func:`nonlinear_roll_floquet` measures the same growth rate in the full
nonlinear model (variational equation along its periodic in-plane orbit). The two agree as
:math:`A_0 \to 0`; Eq. 19 alone does not. :func:`matrix_with_roll` is the uncoupled baseline:
Eqs. 17-19 as one 6x6 system, in which roll does not see the in-plane motion.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stsbook import validation as _v
from stsbook.inplane import control as _control
from stsbook.inplane.pitch_length import _point_setup, system
from stsbook import floquet as _fl
from stsbook.results import Result
from stsbook.roll import equation as _roll
from stsbook.roll.variants import check_variant

__all__ = ["InPlaneResponse", "inplane_forced_response", "coupled_roll_floquet",
           "nonlinear_roll_floquet", "matrix_with_roll"]


def _check_point(omega, mass_ratio, amplitude_ratio, model):
    """The public boundary's checks: one point (three scalars in range) and a model name."""
    from stsbook.consistent.response import check_model

    om = _v.check_omega(_v.check_scalar(omega, "omega"))
    mu = _v.check_mass_ratio(_v.check_scalar(mass_ratio, "mass_ratio"))
    a = _v.check_amplitude(_v.check_scalar(amplitude_ratio, "amplitude_ratio"))
    return om, mu, a, check_model(model)


@dataclass(frozen=True)
class InPlaneResponse(Result):
    r"""Periodic in-plane response :math:`x_p(\tau) = \mathrm{Re}[X e^{i\Omega\tau}]`, first order in :math:`A_0`.

    Calling it with :math:`\tau` (float or array) gives :math:`x_p(\tau)`, shape ``(4,) + tau.shape``.

    Attributes
    ----------
    X : ndarray of complex, shape (4,)
        Complex amplitude of :math:`(\epsilon, \epsilon', \theta, \theta')`.
    omega : float
        :math:`\Omega`.
    """

    X: np.ndarray
    omega: float

    def __call__(self, tau):
        return np.real(np.multiply.outer(self.X, np.exp(1j * self.omega * np.asarray(tau))))


def inplane_forced_response(omega, mass_ratio, amplitude_ratio, *, law="ref4", model="consistent"):
    r"""Periodic solution of the closed-loop Eqs. 17-18 driven by their pure :math:`A_0` forcing.

    .. math:: x' = (A - BK)x + F_c\cos\Omega\tau + F_s\sin\Omega\tau, \quad
              F_s = -\tfrac{4}{\pi}\tfrac{m_t}{m_s+m_t}\,a\,\Omega\,\hat e_2, \quad
              F_c = \tfrac{f\,a}{\pi(m_s/m_t + 1/3)}\,\hat e_4 ,

    (forcing terms as derived; :math:`a = A_0/l_c`), :math:`f = 3 - \Omega^2` in the consistent
    model (``model="consistent"``, internal forces cancel), :math:`f = 3` in the paper's
    (``model="paper"``, Eq. 18). Products of :math:`A_0` with the state are of second order in
    the response and are left out. See :mod:`stsbook.consistent.response` for the full treatment.

    Parameters
    ----------
    omega : float
        :math:`\Omega > 0`.
    mass_ratio : float
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float
        :math:`A_0/l_c`.
    law : {"ref4", "rupp", "none"}, TensionLaw or None
        Tension law (:func:`stsbook.inplane.control.resolve_law`).
    model : {"consistent", "paper"}
        Which pitch forcing (see above).

    Returns
    -------
    InPlaneResponse

    Raises
    ------
    ValueError
        If a parameter is out of range or not a single number, or ``law`` or ``model`` is unknown
        (the message names it).
    """
    omega, mu, a, model = _check_point(omega, mass_ratio, amplitude_ratio, model)
    return _forced_response(omega, mu, a, law, model)


def _forced_response(omega, mu, a, law, model):
    from stsbook.consistent.response import pitch_forcing

    law = _control.resolve_law(law, mu)
    Acl = _control.closed_loop_matrix(mu, law=law)
    F_s = np.array([0.0, -(4 / np.pi) * a * omega / (mu + 1.0), 0.0, 0.0])
    F_c = np.array([0.0, 0.0, 0.0, float(pitch_forcing(omega, model=model)) * a / (np.pi * (mu + 1.0 / 3.0))])
    X = np.linalg.solve(1j * omega * np.eye(4) - Acl, F_c - 1j * F_s)
    return InPlaneResponse(X, float(omega))


def coupled_roll_floquet(omega, mass_ratio, amplitude_ratio, *, law="ref4", model="consistent"):
    r"""Floquet analysis of the first-order roll equation with in-plane feedback (module docstring).

    Parameters
    ----------
    omega : float
        :math:`\Omega > 0`.
    mass_ratio : float
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float
        :math:`A_0/l_c`.
    law : {"ref4", "rupp", "none"}, TensionLaw or None
        Tension law of the in-plane response.
    model : {"consistent", "paper"}
        The in-plane forcing of the consistent model (default) or the paper's.

    Returns
    -------
    stsbook.floquet.FloquetResult
        The 2x2 roll monodromy over :math:`T = 2\pi/\Omega` and its verdict.

    Raises
    ------
    ValueError
        If a parameter is out of range or not a single number, or ``law`` or ``model`` is unknown
        (the message names it).
    """
    omega, mu, a, model = _check_point(omega, mass_ratio, amplitude_ratio, model)
    resp = _forced_response(omega, mu, a, law, model)
    B = float(_roll.b0(mu, a))
    m2 = (2 * mu + 1) / (mu + 1 / 3)

    def E(t):
        x = resp(t)
        k = 4.0 - 2.0 * x[3] - B * omega * np.sin(omega * t)
        return np.array([[0.0, 1.0], [-k, -m2 * x[1]]])

    return _fl.floquet(E, 2 * np.pi / omega, 2)


def nonlinear_roll_floquet(omega, mass_ratio, amplitude_ratio, *, law="ref4", settle_periods=60,
                           delta=1e-7, rtol=1e-11, atol=1e-15, model="consistent"):
    r"""Small-roll Floquet multipliers of the full nonlinear model.

    The plane :math:`\phi = 0` is invariant, so a small roll obeys the variational equation along
    the in-plane orbit. The in-plane motion is first run with :math:`\phi = 0` for
    ``settle_periods`` vibration periods (the tension law damps its transient), then two runs of one
    period with :math:`(\phi, \phi') = (\delta, 0)` and :math:`(0, \delta)` give the columns of the
    roll monodromy (error :math:`O(\delta)` relative).

    Parameters
    ----------
    omega : float
        :math:`\Omega > 0`.
    mass_ratio : float
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float
        :math:`A_0/l_c`.
    law : {"ref4", "rupp", "none"}, TensionLaw or None
        Tension law of the nonlinear runs.
    settle_periods : float
        Vibration periods run first with :math:`\phi = 0` to let the in-plane transient decay.
    delta : float
        Initial roll (rad) or roll rate of the two one-period runs.
    rtol, atol : float
        Tolerances of :func:`stsbook.model.dynamics.simulate`.
    model : {"consistent", "paper"}
        The nonlinear model's elastic choice.

    Returns
    -------
    stsbook.floquet.FloquetResult
        The measured 2x2 roll monodromy over :math:`T = 2\pi/\Omega` and its verdict.

    Raises
    ------
    ValueError
        If a parameter is out of range or not a single number, or ``law`` or ``model`` is unknown
        (the message names it; the tolerances are checked by :func:`stsbook.model.dynamics.simulate`).
    """
    from stsbook.model.choices import CONSISTENT, PAPER
    from stsbook.model.dynamics import simulate

    omega, mass_ratio, amplitude_ratio, model = _check_point(omega, mass_ratio, amplitude_ratio, model)
    settle_periods = _v.check_positive(settle_periods, "settle_periods", "vibration periods run before the roll")
    delta = _v.check_positive(delta, "delta", "size of the roll perturbations, rad")
    if delta > 0.01:
        raise ValueError(f"delta (size of the roll perturbations, rad) must be in (0, 0.01]: a small "
                         f"roll (got {delta!r})")
    choices = CONSISTENT if model == "consistent" else PAPER

    T = 2 * np.pi / omega
    per_orbit = omega                      # vibration periods per orbit
    base = simulate(omega, mass_ratio, amplitude_ratio, phi0=0.0, orbits=settle_periods / per_orbit,
                    law=law, samples_per_orbit=4 * per_orbit, rtol=rtol, atol=atol, choices=choices)
    y = dict(eps0=base.eps[-1], eps_rate0=base.eps_rate[-1], theta0=base.theta[-1],
             theta_rate0=base.theta_rate[-1])
    tau0 = base.tau[-1]
    cols = []
    for phi0, phid0 in ((delta, 0.0), (0.0, delta)):
        run = simulate(omega, mass_ratio, amplitude_ratio, phi0=phi0, phi_rate0=phid0, orbits=1 / per_orbit,
                       law=law, samples_per_orbit=2 * per_orbit, rtol=rtol, atol=atol, tau0=tau0,
                       choices=choices, **y)
        cols.append([run.phi[-1] / delta, run.phi_rate[-1] / delta])
    Z = np.array(cols).T
    return _fl.analyze(Z, T)


def matrix_with_roll(tau, omega, mass_ratio, amplitude_ratio, *, law="ref4", variant="eq23-with-omega"):
    r"""6x6 block matrix for the state :math:`(\epsilon, \epsilon', \theta, \theta', \phi, \phi')`.

    The linear roll equation (Eq. 19) decouples from pitch and length, so
    :math:`E_6 = \mathrm{diag}(E(\tau), [[0, 1], [-p(\tau), 0]])` with :math:`p` from
    :func:`stsbook.roll.equation.coefficient`. Its monodromy overlaps both the 4x4 in-plane
    and the 2x2 roll analyses (a consistency check of the general engine).

    Parameters
    ----------
    tau : float
        Orbital angle :math:`\tau = \omega_c t`.
    omega : float
        :math:`\Omega = \omega/\omega_c > 0`.
    mass_ratio : float
        :math:`m_s/m_t \ge 0`.
    amplitude_ratio : float
        :math:`A_0/l_c`, below :func:`stsbook.inplane.pitch_length.max_amplitude`.
    law : TensionLaw, {"ref4", "rupp", "none"} or four gains
        Tension control law (:func:`stsbook.inplane.control.resolve_law`; named laws take their default gains at this
        mass ratio).
    variant : {"eq23-with-omega", "printed-eq23"}
        Which roll equation (:mod:`stsbook.roll.variants`).

    Returns
    -------
    ndarray, shape (6, 6)

    Raises
    ------
    ValueError
        If a parameter is out of range (the message names it).
    """
    from stsbook.roll.equation import b0, coefficient

    tau = _v.check_finite(tau, "tau", "orbital angle, rad")
    omega, cf, law = _point_setup(omega, mass_ratio, amplitude_ratio, law)
    variant = check_variant(variant)
    out = np.zeros((6, 6))
    out[:4, :4] = system(tau, omega, cf=cf, gains=law.gains)[0][0]
    out[4, 5] = 1.0
    out[5, 4] = -coefficient(tau, omega, b0_value=float(b0(cf.mass_ratio, cf.amplitude_ratio)), variant=variant)
    return out
