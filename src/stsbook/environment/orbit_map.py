r"""The one-orbit map of the forced, damped roll equation at integer :math:`\Omega` (exact histories).

The roll equation with a forcing (Eq. 19 with the drag torque) and, optionally, the damping and
extra stiffness of the linearised drag,

.. math:: \phi'' + c(\tau)\,\phi' + \big[4 - B_0\Omega\sin\Omega\tau + \delta k(\tau)\big]\,\phi = f(\tau),

is linear. When :math:`\Omega` is an integer every coefficient has the orbital period :math:`2\pi`,
and with :math:`y = (\phi, \phi')` one orbit is the affine map :math:`y_{N+1} = M y_N + g`
(:math:`M` the monodromy, :math:`g` the state after one orbit from rest), so exactly

.. math:: y_N = y_p + M^N (y_0 - y_p), \qquad y_p = (I - M)^{-1} g .

The growing-mode amplitude is :math:`c = \ell_u\cdot(y_0 - y_p)` with :math:`\ell_u` the left
eigenvector of the unstable multiplier of :math:`M`. One integration over one orbit (with the
fundamental matrix and the particular solution stored densely) then gives hundreds of orbits of
history at no further cost: the Fig. 4 runs of :mod:`stsbook.environment.forced_roll` and
:mod:`stsbook.environment.drag_roll`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from stsbook import validation as _v
from stsbook.roll.equation import coefficient
from stsbook.roll.floquet import floquet_roll
from stsbook.roll.variants import check_variant

__all__ = ["OrbitMap", "orbit_map"]


def _check_whole_omega(omega):
    """``omega`` checked as a whole number (the one-orbit map needs period 2 pi), as a float."""
    om = _v.check_omega(omega)
    if abs(om - round(om)) > 1e-12:
        raise ValueError(f"omega must be a whole number for the one-orbit map (got {omega!r})")
    return float(om)


def _whole_orbits(orbits, least):
    """``orbits`` as an int, checked to be a whole number >= ``least``."""
    try:
        n = int(orbits)
    except (TypeError, ValueError, OverflowError):
        n = None
    if n is None or n != orbits or n < least:
        raise ValueError(f"orbits must be a whole number >= {least} here (got {orbits!r})")
    return n


@dataclass(frozen=True)
class OrbitMap:
    """One-orbit map y -> M y + g of the forced roll equation (integer Omega), with dense data.

    Attributes
    ----------
    M : ndarray (2, 2)
        Monodromy over one orbit (tau = 2 pi), equal to the Floquet Z(T)^Omega.
    g : ndarray (2,)
        State after one orbit from rest under the forcing.
    periodic_state : ndarray (2,)
        y_p = (I - M)^-1 g, the start of the 2 pi-periodic forced solution.
    multiplier : float
        Unstable eigenvalue of M (growth factor per orbit).
    left_vector, right_vector : ndarray (2,)
        Eigenvectors of that eigenvalue with left . right = 1; right is scaled so that the
        growing mode's |phi| peaks at 1 over the first orbit (so c is a roll amplitude).
    s : ndarray
        Orbital angles in [0, 2 pi] of the dense one-orbit data.
    fundamental : ndarray (len(s), 2, 2)
        Fundamental matrix Phi(s), Phi(0) = I.
    particular : ndarray (len(s), 2)
        Forced state from rest, so y(2 pi N + s) = Phi(s) y_N + particular(s).
    """

    M: np.ndarray
    g: np.ndarray
    periodic_state: np.ndarray
    multiplier: float
    left_vector: np.ndarray
    right_vector: np.ndarray
    s: np.ndarray
    fundamental: np.ndarray
    particular: np.ndarray

    @property
    def periodic_amplitude(self):
        """Peak :math:`|\\phi|` over one orbit of the periodic forced solution (from :attr:`periodic_state`)."""
        return float(np.max(np.abs(self.fundamental[:, 0, :] @ self.periodic_state + self.particular[:, 0])))

    def growing_amplitude(self, y0, forced=True):
        """Amplitude c of the growing mode for initial state y0 (with or without the forcing).

        Parameters
        ----------
        y0 : array_like, shape (2,)
            Initial :math:`(\\phi, \\phi')` in the forcing's unit (rad or deg; per rad of
            :math:`\\tau` for the rate).
        forced : bool
            Measure against the periodic forced solution (:math:`c = \\ell_u\\cdot(y_0 - y_p)`)
            rather than against rest (:math:`c = \\ell_u\\cdot y_0`).

        Returns
        -------
        float
            :math:`c`, a peak roll amplitude of the growing mode over the first orbit (unit of ``y0``).
        """
        y0 = np.asarray(y0, dtype=float)
        d = y0 - self.periodic_state if forced else y0
        return float(self.left_vector @ d)

    def state_after(self, orbits, y0, forced=True):
        """Exact state after a whole number of orbits, y_p + M^N (y0 - y_p).

        Parameters
        ----------
        orbits : int
            Number of whole orbits :math:`N \\ge 0`.
        y0 : array_like, shape (2,)
            Initial :math:`(\\phi, \\phi')` in the forcing's unit.
        forced : bool
            With the forcing (:math:`y_p` from :attr:`periodic_state`) or without (:math:`y_p = 0`).

        Returns
        -------
        ndarray, shape (2,)
            :math:`(\\phi, \\phi')` at :math:`\\tau = 2\\pi N`.

        Raises
        ------
        ValueError
            If ``orbits`` is not a whole number >= 0.
        """
        n = _whole_orbits(orbits, 0)
        yp = self.periodic_state if forced else np.zeros(2)
        return yp + np.linalg.matrix_power(self.M, n) @ (np.asarray(y0, dtype=float) - yp)

    def history(self, orbits, y0, forced=True):
        """(orbits, phi) over ``orbits`` whole orbits from y0, orbit by orbit from the map (fast).

        Within orbit :math:`N` the state is :math:`\\Phi(s)\\,y_N` plus the particular part,
        so the history is exact at the dense angles :attr:`s` without integrating again.

        Parameters
        ----------
        orbits : int
            Number of whole orbits, >= 1.
        y0 : array_like, shape (2,)
            Initial :math:`(\\phi, \\phi')` in the forcing's unit.
        forced : bool
            With or without the forcing.

        Returns
        -------
        tuple of ndarray
            ``(t, phi)``, each of shape ``(orbits * (len(s) - 1) + 1,)``: time in orbits and roll
            angle in the unit of ``y0``.

        Raises
        ------
        ValueError
            If ``orbits`` is not a whole number >= 1.
        """
        n = _whole_orbits(orbits, 1)
        y = np.asarray(y0, dtype=float)
        part = self.particular[:, 0] if forced else 0.0 * self.particular[:, 0]
        g = self.g if forced else np.zeros(2)
        phis = []
        for _ in range(n):
            phis.append(self.fundamental[:-1, 0, :] @ y + part[:-1])
            y = self.M @ y + g
        phis.append(np.array([y[0]]))
        t = (np.arange(n)[:, None] + self.s[None, :-1] / (2 * np.pi)).ravel()
        return np.append(t, float(n)), np.concatenate(phis)


def orbit_map(omega, mass_ratio, amplitude_ratio, *, forcing, variant="eq23-with-omega", samples=400,
              damping=None, stiffness=None):
    """The one-orbit map of phi'' + c phi' + (p(tau) + dk) phi = f(tau) for integer ``omega`` (see module doc).

    ``damping`` and ``stiffness`` are optional 2 pi-periodic callables c(tau) and dk(tau) (the
    linearised drag of :mod:`stsbook.environment.linear_drag`; none by default).

    Parameters
    ----------
    omega : float
        :math:`\\Omega = \\omega/\\omega_c`, a whole number (so the system has period :math:`2\\pi`).
    mass_ratio : float
        :math:`m_s/m_t`.
    amplitude_ratio : float
        :math:`A_0/l_c`.
    forcing : callable
        :math:`f(\\tau)`, 2 pi-periodic, in the unit wanted for :math:`\\phi` (e.g. a
        :class:`~stsbook.environment.generalized_forces.RollForcing`).
    variant : str
        Roll equation, ``"eq23-with-omega"`` (Eqs. 19-21) or ``"printed-eq23"``.
    samples : int
        Intervals of the dense one-orbit data (:attr:`OrbitMap.s`).
    damping, stiffness : callable, optional
        :math:`c(\\tau)` and :math:`\\delta k(\\tau)`, per radian and per radian squared.

    Returns
    -------
    OrbitMap
        :math:`M`, :math:`g`, :math:`y_p`, the unstable eigenpair and the dense data.

    Raises
    ------
    ValueError
        If ``omega`` is not a whole number or an argument is out of range.
    RuntimeError
        If the one-orbit integration fails.
    """
    variant = check_variant(variant)
    omega = _check_whole_omega(omega)
    fl = floquet_roll(omega, mass_ratio, amplitude_ratio, variant=variant)
    B = fl.b0

    def rhs(t, y):
        p = coefficient(t, omega, b0_value=B, variant=variant)
        c = 0.0
        if stiffness is not None:
            p = p + float(stiffness(t))
        if damping is not None:
            c = float(damping(t))
        return [y[1], -p * y[0] - c * y[1], y[3], -p * y[2] - c * y[3], y[5],
                -p * y[4] - c * y[5] + float(forcing(t))]

    s = np.linspace(0.0, 2.0 * np.pi, int(samples) + 1)
    sol = solve_ivp(rhs, (0.0, 2.0 * np.pi), [1.0, 0.0, 0.0, 1.0, 0.0, 0.0], method="DOP853",
                    rtol=1e-12, atol=1e-14, max_step=fl.period / 16, t_eval=s)
    if not sol.success:
        raise RuntimeError(f"one-orbit integration failed: {sol.message}")
    Y = sol.y.T
    fund = np.stack([np.stack([Y[:, 0], Y[:, 2]], -1), np.stack([Y[:, 1], Y[:, 3]], -1)], 1)
    part = Y[:, 4:6].copy()
    M, g = fund[-1], part[-1]
    yp = np.linalg.solve(np.eye(2) - M, g)
    w, V = np.linalg.eig(M)
    j = int(np.argmax(np.abs(w)))
    lam = float(np.real(w[j]))
    right = np.real(V[:, j])
    right = right / np.max(np.abs(fund[:, 0, :] @ right))
    wl, U = np.linalg.eig(M.T)
    left = np.real(U[:, int(np.argmin(np.abs(wl - lam)))])
    left = left / (left @ right)
    return OrbitMap(M=M, g=g, periodic_state=yp, multiplier=lam, left_vector=left,
                    right_vector=right, s=s, fundamental=fund, particular=part)
