r"""The roll of Fig. 4 with drag that depends on the motion: forcing only, linearised, or full.

Three drag models for the roll equation (Eq. 19, the paper's parametric term):

``"forcing"``
    The Fig. 4 chapter's model: the torque of the vertical line held fixed,
    :math:`\phi'' + [4 - B_0\Omega\sin\Omega\tau]\phi = f(\tau)`
    (:func:`stsbook.environment.forced_roll.fig4_forcing`, dynamics normalisation).
``"linearised"``
    About the drag-tilted equilibrium: the torque there, plus the damping and stiffness of
    :mod:`stsbook.environment.linear_drag`,
    :math:`\phi'' + c_\phi(\tau)\phi' + [k_\phi(\tau) - B_0\Omega\sin\Omega\tau]\phi = q_\phi(\tau, y_e)`.
``"full"``
    The roll torque evaluated on the moving line at every step (pitch held on its periodic
    equilibrium), :math:`\phi'' + [(1-\bar\theta')^2 + 3\cos^2\bar\theta - B_0\Omega\sin\Omega\tau]\phi
    = q_\phi(\tau, y_e + (0, 0, 0, 0, \phi, \phi'))`; nothing linearised in the drag.

The roll is carried in degrees (as in Figs. 3-4); the full model converts to radians for the drag.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from stsbook import validation as _v
from stsbook.environment.drag import PAPER_DRAG
from stsbook.environment.drag_floquet import floquet_roll_drag
from stsbook.environment.drag_loads import drag_loads
from stsbook.environment.equilibrium import roll_frequency
from stsbook.environment.forced_roll import _time_ratio, fig4_forcing, time_to_amplitude
from stsbook.environment.generalized_forces import RollForcing
from stsbook.environment.linear_drag import linearised_drag
from stsbook.environment.orbit_map import _check_whole_omega, orbit_map
from stsbook.results import Result
from stsbook.roll.equation import coefficient
from stsbook.roll.floquet import floquet_roll
from stsbook.roll.variants import check_variant

__all__ = ["DRAG_MODELS", "DragRoll", "Fig4Drag", "equilibrium_forcing", "fig4_drag", "simulate_drag_roll"]

DRAG_MODELS = ("forcing", "linearised", "full")


def _check_model(drag_model):
    if drag_model not in DRAG_MODELS:
        raise ValueError(f"drag_model must be one of {', '.join(DRAG_MODELS)} (got {drag_model!r})")


def equilibrium_forcing(linear, harmonics=12):
    r"""Fourier series of the roll torque :math:`q_\phi(\tau, y_e)` at the tilted equilibrium, in degrees.

    The right-hand side of the ``"linearised"`` model (module docstring), already in the units
    of Eq. 19 (:attr:`LinearDrag.loads`), so the forcing's ``inertia`` and ``orbital_rate`` are NaN.

    Parameters
    ----------
    linear : LinearDrag
        The linearised drag (:func:`stsbook.environment.linear_drag.linearised_drag`).
    harmonics : int
        Highest orbital harmonic kept (at most half the samples per orbit).

    Returns
    -------
    stsbook.environment.generalized_forces.RollForcing
        Evaluates to degrees per unit :math:`\tau^2`; ``pitch_offset`` is the equilibrium's
        :math:`\bar\theta`, rad.
    """
    f = linear.loads[:, 2]
    n = f.size
    c = np.fft.rfft(f) / n
    K = min(int(harmonics), c.size - 1)
    a, b = 2.0 * c.real[:K + 1], -2.0 * c.imag[:K + 1]
    a[0] *= 0.5
    b[0] = 0.0
    if n % 2 == 0 and K == c.size - 1:
        a[-1] *= 0.5
        b[-1] *= 0.5
    return RollForcing(a=a, b=b, inertia=float("nan"), orbital_rate=float("nan"),
                       pitch_offset=linear.equilibrium.theta_mean, scale=180.0 / math.pi)


def _periodic(samples):
    """Callable 2 pi-periodic trigonometric interpolant of equally spaced samples over one orbit."""
    n = samples.size
    c = np.fft.rfft(samples) / n
    c[1:] *= 2.0
    if n % 2 == 0:
        c[-1] *= 0.5
    k = np.arange(c.size)
    re, im = c.real.copy(), c.imag.copy()

    def f(t):
        ph = k * t
        return float(np.dot(re, np.cos(ph)) - np.dot(im, np.sin(ph)))
    return f


@dataclass(frozen=True)
class DragRoll(Result):
    """A roll history with one of the drag models (degrees).

    Its :meth:`~stsbook.results.Result.as_dict` with ``series=False`` is a summary: the inputs,
    then ``max_roll_deg``, ``final_roll_deg`` and ``orbits_to_1deg``.

    Attributes
    ----------
    tau, phi, phidot : ndarray
        Orbital angle (rad), roll (deg) and its rate (deg per radian).
    drag_model : str
    omega, mass_ratio, amplitude_ratio : float
    """

    tau: np.ndarray
    phi: np.ndarray
    phidot: np.ndarray
    drag_model: str
    omega: float
    mass_ratio: float
    amplitude_ratio: float

    _json_series = ("tau", "phi", "phidot")
    _json_extra = ("max_roll_deg", "final_roll_deg", "orbits_to_1deg")

    @property
    def orbits(self):
        """Time in orbits, :math:`\\tau/2\\pi`."""
        return self.tau / (2.0 * np.pi)

    @property
    def max_roll_deg(self):
        """Largest :math:`|\\phi|` of the run, degrees."""
        return float(np.max(np.abs(self.phi)))

    @property
    def final_roll_deg(self):
        """:math:`\\phi` at the end of the run, degrees."""
        return float(self.phi[-1])

    @property
    def orbits_to_1deg(self):
        """First time :math:`|\\phi|` reaches 1 degree, orbits (None if it never does within the run)."""
        return time_to_amplitude(self.orbits, self.phi, 1.0)


def simulate_drag_roll(omega, mass_ratio, amplitude_ratio, *, phi0_deg, drag_model="linearised",
                       model=PAPER_DRAG, orbits=20.0, variant="eq23-with-omega", u0=0.0, samples_per_orbit=200,
                       nodes=24, rtol=1e-10, atol=1e-12):
    r"""Integrate the roll with one of :data:`DRAG_MODELS` from :math:`\phi = \phi_0`, :math:`\phi' = 0`.

    ``u0`` is the argument of latitude at :math:`\tau = 0` (rad). Direct integration (any
    :math:`\Omega`); the ``"full"`` model costs one drag quadrature per step.

    Parameters
    ----------
    omega : float
        :math:`\Omega = \omega/\omega_c`.
    mass_ratio : float
        :math:`m_s/m_t`.
    amplitude_ratio : float
        :math:`A_0/l_c`.
    phi0_deg : float
        Initial roll, degrees (rate 0).
    drag_model : str
        One of :data:`DRAG_MODELS`.
    model : DragModel
        The system and atmosphere.
    orbits : float
        Length of the run, orbits (> 0).
    variant : str
        Roll equation, ``"eq23-with-omega"`` (Eqs. 19-21) or ``"printed-eq23"``.
    u0 : float
        Argument of latitude at :math:`\tau = 0`, rad.
    samples_per_orbit : int
        Output points per orbit.
    nodes : int
        Gauss-Legendre points along the tether (linearisation and ``"full"`` drag).
    rtol, atol : float
        Tolerances of the DOP853 integration.

    Returns
    -------
    DragRoll
        :math:`\phi` (deg) and :math:`\phi'` (deg per radian) on the output grid.

    Raises
    ------
    ValueError
        For an unknown ``drag_model``, an out-of-range argument, or no drag equilibrium.
    RuntimeError
        If the integration fails.
    """
    variant = check_variant(variant)
    _check_model(drag_model)
    fl = floquet_roll(omega, mass_ratio, amplitude_ratio, variant=variant)
    om, mu, amp, B = fl.omega, fl.mass_ratio, fl.amplitude_ratio, fl.b0
    orbits = _v.check_positive(orbits, "orbits", "run length in orbits")
    u0 = float(u0)
    n = max(int(math.ceil(orbits * samples_per_orbit)) + 1, 2)
    tau = np.linspace(0.0, 2.0 * np.pi * orbits, n)
    if drag_model == "forcing":
        f = fig4_forcing(mu, model=model, normalisation="dynamics").shifted(u0)

        def rhs(t, y):
            return [y[1], -coefficient(t, om, b0_value=B, variant=variant) * y[0] + f(t)]
    else:
        ld = linearised_drag(mu, model=model, nodes=nodes)
        eq = ld.equilibrium
        if drag_model == "linearised":
            f = equilibrium_forcing(ld).shifted(u0)
            dk = _periodic(ld.roll_stiffness(eq.tau) - 4.0)
            cph = _periodic(-ld.jacobian[:, 2, 5])

            def rhs(t, y):
                p = coefficient(t, om, b0_value=B, variant=variant) + dk(t + u0)
                return [y[1], -p * y[0] - cph(t + u0) * y[1] + f(t)]
        else:
            kg = _periodic(roll_frequency(eq.theta, eq.theta_rate) ** 2 - 4.0)
            th, thr = _periodic(eq.theta), _periodic(eq.theta_rate)
            deg = math.pi / 180.0

            def rhs(t, y):
                u = t + u0
                state = np.array([eq.eps_mean, 0.0, th(u), thr(u), y[0] * deg, y[1] * deg])
                q = drag_loads(om, mu, amp, u, state, model=model, nodes=nodes).generalized[0, 2] / deg
                p = coefficient(t, om, b0_value=B, variant=variant) + kg(u)
                return [y[1], -p * y[0] + q]
    sol = solve_ivp(rhs, (0.0, tau[-1]), [float(phi0_deg), 0.0], t_eval=tau, method="DOP853", rtol=rtol,
                    atol=atol, max_step=fl.period / 8)
    if not sol.success:
        raise RuntimeError(f"roll simulation failed: {sol.message}")
    return DragRoll(tau=sol.t, phi=sol.y[0], phidot=sol.y[1], drag_model=drag_model, omega=om, mass_ratio=mu,
                    amplitude_ratio=amp)


@dataclass(frozen=True)
class Fig4Drag:
    r"""Fig. 4 re-run with the linearised state-dependent drag (exact one-orbit maps, integer :math:`\Omega`).

    Attributes
    ----------
    orbits : ndarray
    phi_free, phi_forcing, phi_drag : ndarray
        Roll (deg): parametric only (Fig. 3), with the drag as forcing (the Fig. 4 chapter),
        with the linearised drag (tilt, damping, stiffness and the torque at the tilt).
    floquet : RollDragFloquet
        Growth with and without drag at this point.
    forced_amplitude_forcing, forced_amplitude_drag : float
        Peak of the periodic forced solution with each model, deg (NaN where none exists).
    """

    orbits: np.ndarray
    phi_free: np.ndarray
    phi_forcing: np.ndarray
    phi_drag: np.ndarray
    floquet: object
    forced_amplitude_forcing: float
    forced_amplitude_drag: float

    def times_to(self, amplitude_deg):
        """Orbits to reach ``amplitude_deg``: (free, forcing, drag); None where never within the run.

        Parameters
        ----------
        amplitude_deg : float
            Roll amplitude threshold, degrees (> 0).

        Returns
        -------
        tuple of (float or None)
            Times in orbits for :attr:`phi_free`, :attr:`phi_forcing`, :attr:`phi_drag`.
        """
        return tuple(time_to_amplitude(self.orbits, p, amplitude_deg)
                     for p in (self.phi_free, self.phi_forcing, self.phi_drag))

    def speedup(self, amplitude_deg, model="drag"):
        """t_free / t_model to reach ``amplitude_deg`` (None if either never does).

        Parameters
        ----------
        amplitude_deg : float
            Roll amplitude threshold, degrees (> 0).
        model : {"drag", "forcing"}
            ``"drag"``: :attr:`phi_drag` (the linearised drag); ``"forcing"``: :attr:`phi_forcing`
            (the drag as a forcing only).

        Returns
        -------
        float or None
            The ratio (> 1: that model diverges sooner than the drag-free roll).

        Raises
        ------
        ValueError
            If ``model`` is neither ``"drag"`` nor ``"forcing"``.
        """
        if model not in ("drag", "forcing"):
            raise ValueError(f"model must be 'drag' or 'forcing' (got {model!r})")
        t0, tf, td = self.times_to(amplitude_deg)
        return _time_ratio(t0, td if model == "drag" else tf)

    def as_dict(self):
        """A JSON-ready summary (no series).

        Returns
        -------
        dict
            ``floquet`` (:meth:`RollDragFloquet.as_dict`), the forced amplitudes and the peak and
            final roll, degrees.
        """
        return {"floquet": self.floquet.as_dict(), "forced_amplitude_forcing_deg": self.forced_amplitude_forcing,
                "forced_amplitude_drag_deg": self.forced_amplitude_drag,
                "max_roll_drag_deg": float(np.max(np.abs(self.phi_drag))),
                "final_roll_drag_deg": float(self.phi_drag[-1]),
                "max_roll_forcing_deg": float(np.max(np.abs(self.phi_forcing)))}


def fig4_drag(omega=4.0, mass_ratio=0.01, amplitude_ratio=0.2, *, phi0_deg=0.02, orbits=40, model=PAPER_DRAG,
              variant="eq23-with-omega", linear=None):
    """Fig. 4 (roll from ``phi0_deg`` at integer ``omega``) with and without the state-dependent drag.

    Parameters
    ----------
    omega : float
        :math:`\\Omega`, a whole number (exact one-orbit maps).
    mass_ratio : float
        :math:`m_s/m_t`.
    amplitude_ratio : float
        :math:`A_0/l_c`.
    phi0_deg : float
        Initial roll, degrees (rate 0).
    orbits : int
        Length of the run, whole orbits.
    model : DragModel
        The system and atmosphere.
    variant : str
        Roll equation, ``"eq23-with-omega"`` (Eqs. 19-21) or ``"printed-eq23"``.
    linear : LinearDrag, optional
        Precomputed linearised drag at ``mass_ratio``.

    Returns
    -------
    Fig4Drag
        The three histories (deg), the Floquet result with drag and the forced amplitudes.

    Raises
    ------
    ValueError
        If ``omega`` is not a whole number, an argument is out of range, or no drag
        equilibrium exists.
    """
    variant = check_variant(variant)
    om = _check_whole_omega(omega)
    ld = linear if linear is not None else linearised_drag(mass_ratio, model=model)
    fr = floquet_roll_drag(om, mass_ratio, amplitude_ratio, model=model, variant=variant, linear=ld)
    y0 = [float(phi0_deg), 0.0]
    m_forcing = orbit_map(om, mass_ratio, amplitude_ratio,
                          forcing=fig4_forcing(mass_ratio, model=model, normalisation="dynamics"), variant=variant)
    eq = ld.equilibrium
    m_drag = orbit_map(om, mass_ratio, amplitude_ratio, forcing=equilibrium_forcing(ld), variant=variant,
                       damping=_periodic(-ld.jacobian[:, 2, 5]),
                       stiffness=_periodic(ld.roll_stiffness(eq.tau) - 4.0))
    t, free = m_forcing.history(orbits, y0, forced=False)
    _, forced = m_forcing.history(orbits, y0, forced=True)
    _, drag = m_drag.history(orbits, y0, forced=True)
    return Fig4Drag(orbits=t, phi_free=free, phi_forcing=forced, phi_drag=drag, floquet=fr,
                    forced_amplitude_forcing=m_forcing.periodic_amplitude,
                    forced_amplitude_drag=m_drag.periodic_amplitude)
