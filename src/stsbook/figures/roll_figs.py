r"""The roll's time history: the paper's Fig. 3 (Section V of Bainum, Diarra & Kumar 1985).

Every public figure function takes keyword arguments only, with defaults that draw the
book's figure, and returns a :class:`matplotlib.figure.Figure` built without
pyplot (so explorers can render hundreds of them without leaking memory);
:func:`stsbook.figures.web.to_png` encodes one. Registered names (``stsbook figures --list``):

========================  ====================================================
``fig3-roll-divergence``  Fig. 3: roll growth at Omega = 4 with the Floquet envelope
========================  ====================================================
"""
from __future__ import annotations

import numpy as np

from stsbook.figures import figure
from stsbook.figures.style import new_figure
from stsbook.roll.simulation import simulate
from stsbook.roll.variants import check_variant

__all__ = ["fig3_roll_divergence", "draw_roll_history", "CROSSOVER_SPAN"]

#: a run drawn to show the growing mode take over lasts this many times the orbit at which it
#: overtakes the decaying one (:attr:`stsbook.roll.simulation.RollSimulation.crossover_orbits`)
CROSSOVER_SPAN = 2.5


# --------------------------------------------------------------------------- Fig. 3


def draw_roll_history(ax, sim, *, color="C0", log=False, phi0_deg=None):
    r"""Draw a roll run :math:`\phi(t)` and, when it grows, its Floquet envelope (dashed).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    sim : stsbook.roll.simulation.RollSimulation
        The run (:func:`stsbook.roll.simulation.simulate`), roll in degrees.
    color : str
        Colour of the run.
    log : bool
        False: :math:`\phi` against time with :math:`\pm` the envelope; True: :math:`|\phi|` on a
        log scale, where the envelope is a straight line of slope :math:`\sigma` per radian.
    phi0_deg : float, optional
        Initial roll, degrees: the log panel's lower limit is 1 % of it (default
        :math:`|\phi(0)|`).

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.
    """
    growing = not sim.floquet.stable
    if log:
        phi0_deg = abs(float(sim.phi[0])) if phi0_deg is None else phi0_deg
        ax.semilogy(sim.orbits, np.abs(sim.phi) + 1e-300, color=color, lw=0.7)
        if growing:
            ax.semilogy(sim.orbits, sim.envelope, "k--", lw=0.8)
        ax.set_ylabel(r"$|\phi|$ (deg)")
        ax.set_xlabel("time (orbits)")
        ax.set_ylim(phi0_deg * 1e-2, max(np.max(np.abs(sim.phi)) * 3, phi0_deg * 10))
        return ax
    ax.plot(sim.orbits, sim.phi, color=color, lw=0.9)
    if growing:
        ax.plot(sim.orbits, sim.envelope, "k--", lw=0.8, label="growing Floquet mode")
        ax.plot(sim.orbits, -sim.envelope, "k--", lw=0.8)
    ax.set_ylabel(r"$\phi$ (deg)")
    if growing:  # the run starts at its largest roll and dips: "best" finds room off the trace
        ax.legend(fontsize=7, loc="best")
    return ax


def _run_past_crossover(omega, mass_ratio, amplitude_ratio, *, variant="eq23-with-omega", shortest=10.0):
    r"""Orbits a run needs to show its growing Floquet mode take over: :data:`CROSSOVER_SPAN`
    times the crossover orbit, rounded up to 10 orbits, and at least ``shortest``.

    From a run at rest (:math:`\phi'(0) = 0`) the roll first shrinks at small :math:`A_0/l_c`
    (it starts almost on the decaying mode) and grows only after the crossover; a shorter run
    looks stable.

    Parameters
    ----------
    omega, mass_ratio, amplitude_ratio : float
        As in :func:`stsbook.roll.simulation.simulate`.
    variant : str
        Roll equation (:mod:`stsbook.roll.variants`).
    shortest : float
        The fewest orbits returned (a stable point, or one that grows from the start).

    Returns
    -------
    float
        Run length in orbits.
    """
    cross = simulate(omega, mass_ratio, amplitude_ratio, phi0=1.0, orbits=1.0, variant=variant,
                     samples_per_orbit=2).crossover_orbits
    if not np.isfinite(cross):
        return float(shortest)
    return float(max(shortest, 10.0 * np.ceil(CROSSOVER_SPAN * cross / 10.0)))


@figure("fig3-roll-divergence", phone="columns")
def fig3_roll_divergence(omega=4.0, mass_ratio=0.01, amplitudes=(0.01, 0.2), orbits=(100.0, 10.0),
                         phi0_deg=0.02, variant="eq23-with-omega", figsize=(9.0, 5.2)):
    r"""The paper's Fig. 3: roll divergence at :math:`\Omega = 4` for two amplitude ratios.

    Top row: :math:`\phi(t)` in degrees with the Floquet envelope :math:`\pm C e^{\sigma\tau}`
    (dashed) from :func:`stsbook.roll.simulation.simulate`. Bottom: :math:`|\phi|` on a log scale,
    where the envelope is a straight line of slope :math:`\sigma` per radian.
    ``orbits`` is the run length, one value for all panels or one per amplitude; the default
    runs :math:`A_0/l_c = 0.01` past the orbit where its growing mode overtakes the decaying one
    (about 43 orbits).

    Parameters
    ----------
    omega : float
        Wave frequency :math:`\Omega = \omega/\omega_c`.
    mass_ratio : float
        :math:`m_s/m_t`.
    amplitudes : sequence of float
        :math:`A_0/l_c` of each column.
    orbits : float or sequence of float, or None
        Run length in orbits, one for all columns or one per amplitude. None (for all, or for
        one amplitude): :data:`CROSSOVER_SPAN` times the orbit where the growing mode overtakes
        the decaying one, rounded up to 10 orbits, and at least 10 orbits.
    phi0_deg : float
        Initial roll, degrees (initial rate zero).
    variant : {"eq23-with-omega", "printed-eq23"}
        Roll equation (:mod:`stsbook.roll.variants`).
    figsize : (float, float)
        Figure size in inches (before fitting to the column).

    Returns
    -------
    matplotlib.figure.Figure
        Built without pyplot (registered: fitted to the book's column).
    """
    variant = check_variant(variant)
    fig = new_figure(figsize)
    axes = fig.subplots(2, len(amplitudes), squeeze=False, sharex="col")
    runs = [orbits] * len(amplitudes) if orbits is None or np.ndim(orbits) == 0 else list(orbits)
    if len(runs) != len(amplitudes):
        raise ValueError(f"orbits must be one value or one per amplitude ({len(amplitudes)}), "
                         f"got {orbits!r}")
    for j, amp in enumerate(amplitudes):
        run = (_run_past_crossover(omega, mass_ratio, amp, variant=variant) if runs[j] is None
               else float(runs[j]))
        sim = simulate(omega, mass_ratio, amp, phi0=phi0_deg, orbits=run, variant=variant,
                       samples_per_orbit=200)
        fl = sim.floquet
        info = "stable" if fl.stable else f"e-folding {fl.e_folding_orbits:.3g} orbits"
        axes[0, j].set_title(rf"$A_0/l_c = {amp:g}$: {info}", fontsize=10)
        draw_roll_history(axes[0, j], sim, color=f"C{j}")
        draw_roll_history(axes[1, j], sim, color=f"C{j}", log=True, phi0_deg=phi0_deg)
    fig.suptitle(rf"Roll at $\Omega = {omega:g}$, $m_s/m_t = {mass_ratio:g}$, "
                 rf"$\phi_0 = {phi0_deg:g}^\circ$ ({variant})", fontsize=10)
    return fig
