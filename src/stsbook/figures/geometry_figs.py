r"""The geometry of the paper's system: Fig. 1 and the prescribed tether mode (Eq. 11).

Every public function takes keyword arguments only, with defaults that draw the
book's figure, and returns a :class:`matplotlib.figure.Figure` built without pyplot.
Registered names (``stsbook figures --list``):

========================  ====================================================
``fig1-geometry``         Fig. 1 redrawn: frames, pitch, roll, the bent tether
``mode-shape``            the prescribed first in-plane mode, Eq. 11
========================  ====================================================
"""
from __future__ import annotations

import numpy as np
from matplotlib.patches import Arc, Circle

from stsbook.figures import figure
from stsbook.figures.style import new_figure

__all__ = ["fig1_geometry", "fig_mode_shape"]


# --------------------------------------------------------------------------- Fig. 1


@figure("fig1-geometry", phone="rows")
def fig1_geometry(theta_deg=25.0, phi_deg=20.0, amplitude=0.12):
    r"""Fig. 1 redrawn: orbit frame :math:`R_0`, pitch :math:`\theta`, roll :math:`\phi`.

    Left: the orbital plane (:math:`X_0` local vertical, :math:`Z_0` in the plane),
    the tether pitched by :math:`\theta` and bent by the mode of Eq. 11 (amplitude
    exaggerated). Right: the view along the velocity, roll :math:`\phi` out of the
    orbital plane towards the orbit normal :math:`Y_0`.

    Parameters
    ----------
    theta_deg : float
        Pitch angle drawn in panel (b), degrees.
    phi_deg : float
        Roll angle drawn in panel (c), degrees.
    amplitude : float
        Drawn mode amplitude :math:`A_0/l_c` (exaggerated for visibility).

    Returns
    -------
    matplotlib.figure.Figure
        Built without pyplot (registered: fitted to the book's column).
    """
    fig = new_figure((9.0, 4.4))
    ax_e, ax_l, ax_r = fig.subplots(1, 3, width_ratios=[1.0, 1.25, 1.0])

    # (a) orbit around the Earth
    ax = ax_e
    ax.add_patch(Circle((0, 0), 1.0, color="#cfe3f5", zorder=0))
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(1.35 * np.cos(t), 1.35 * np.sin(t), "k--", lw=0.8)
    ang = np.deg2rad(60)
    p = 1.35 * np.array([np.cos(ang), np.sin(ang)])
    ax.plot(*p, "ks", ms=6)
    ax.plot(*(p * (1 - 0.25 / 1.35)), "ko", ms=4)
    ax.plot([p[0], p[0] * (1 - 0.25 / 1.35)], [p[1], p[1] * (1 - 0.25 / 1.35)], "k-", lw=1)
    ax.annotate("", xy=p + 0.35 * np.array([-np.sin(ang), np.cos(ang)]), xytext=p,
                arrowprops=dict(arrowstyle="->", color="C3"))
    ax.text(*(p + 0.42 * np.array([-np.sin(ang), np.cos(ang)])), "velocity", color="C3",
            ha="center", fontsize=8)
    ax.annotate("", xy=(0.0, 0.0), xytext=(0.0, 0.0))
    ax.text(0, 0, "Earth\n$O'$", ha="center", va="center", fontsize=9)
    ax.annotate(r"$\omega_c$", xy=(1.35 * np.cos(1.6), 1.35 * np.sin(1.6)), xytext=(-0.6, 1.55),
                arrowprops=dict(arrowstyle="->"), fontsize=10)
    ax.text(p[0] + 0.08, p[1] + 0.08, "Shuttle $O$", fontsize=8)
    ax.set_title("(a) circular orbit", fontsize=10)
    ax.set_xlim(-1.7, 1.7)
    ax.set_ylim(-1.7, 1.8)

    # (b) orbital plane: X0 down along the local vertical, Z0 along the track
    ax = ax_l
    th = np.deg2rad(theta_deg)
    ax.annotate("", xy=(0, -1.15), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax.text(0.04, -1.2, "$X_0$ (local vertical)", fontsize=9, va="top")
    ax.annotate("", xy=(1.0, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax.text(1.02, 0.02, "$Z_0$", fontsize=9)
    s = np.linspace(0, 1, 100)
    e_x = np.array([np.sin(th), -np.cos(th)])      # undeformed tether direction
    e_z = np.array([np.cos(th), np.sin(th)])       # transverse (body z) direction
    bent = np.outer(s, e_x) + amplitude * np.outer(np.sin(np.pi * s), e_z)
    ax.plot(*(np.outer(s, e_x).T), "k:", lw=1)
    ax.plot(*bent.T, "C0-", lw=2)
    ax.plot(0, 0, "ks", ms=8)
    ax.plot(*e_x, "o", color="C1", ms=8)
    ax.text(e_x[0] + 0.06, e_x[1], "subsatellite $m_s$", fontsize=8)
    ax.text(0.08, 0.05, "$O$", fontsize=9)
    ax.add_patch(Arc((0, 0), 0.9, 0.9, theta1=-90, theta2=-90 + theta_deg, color="C3"))
    ax.text(0.12, -0.55, r"$\theta$", color="C3", fontsize=11)
    mid = 0.5 * e_x + amplitude * e_z
    ax.annotate("", xy=mid, xytext=0.5 * e_x,
                arrowprops=dict(arrowstyle="->", color="C2"))
    ax.text(*(mid + 0.04 * e_z + np.array([0.02, 0])),
            r"$\bar q = A_0\cos\omega t\,\sin(\pi x/l_c)\,\hat k$", color="C2", fontsize=8)
    ax.set_title("(b) orbital plane: pitch and the Eq. 11 mode", fontsize=10)
    ax.set_xlim(-0.35, 1.45)
    ax.set_ylim(-1.35, 0.35)

    # (c) cross-track plane: roll out of the orbital plane
    ax = ax_r
    ph = np.deg2rad(phi_deg)
    ax.annotate("", xy=(0, -1.15), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax.text(0.04, -1.2, "$X_0$", fontsize=9, va="top")
    ax.annotate("", xy=(0.9, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax.text(0.9, 0.05, "$Y_0$ (orbit normal,\nopposite $\\vec h$)", fontsize=8, ha="right",
            va="bottom")
    e = np.array([np.sin(ph), -np.cos(ph)])
    ax.plot([0, e[0]], [0, e[1]], "C0-", lw=2)
    ax.plot(0, 0, "ks", ms=8)
    ax.plot(*e, "o", color="C1", ms=8)
    ax.add_patch(Arc((0, 0), 0.9, 0.9, theta1=-90, theta2=-90 + phi_deg, color="C3"))
    ax.text(0.1, -0.56, r"$\phi$", color="C3", fontsize=11)
    ax.text(e[0] + 0.05, e[1], "$x$ (tether line)", fontsize=8)
    ax.set_title("(c) out of plane: roll", fontsize=10)
    ax.set_xlim(-0.5, 1.25)
    ax.set_ylim(-1.35, 0.35)

    for ax in (ax_e, ax_l, ax_r):
        ax.set_aspect("equal")
        ax.axis("off")
    return fig


# --------------------------------------------------------------------------- Eq. 11


@figure("mode-shape", phone="rows")
def fig_mode_shape(phases=8):
    r"""The first in-plane mode of Eq. 11, :math:`q/A_0 = \cos\omega t\,\sin(\pi x/l_c)`,
    at ``phases`` instants over half a wave period, and its string-like node layout.

    Parameters
    ----------
    phases : int
        Number of instants :math:`\omega t` evenly spaced over :math:`[0, \pi]`.

    Returns
    -------
    matplotlib.figure.Figure
        Built without pyplot (registered: fitted to the book's column).
    """
    fig = new_figure((6.4, 3.0))
    ax = fig.subplots()
    x = np.linspace(0, 1, 200)
    cmap = __import__("matplotlib").colormaps["coolwarm"]
    for k, wt in enumerate(np.linspace(0, np.pi, int(phases))):
        ax.plot(x, np.cos(wt) * np.sin(np.pi * x), color=cmap(k / max(phases - 1, 1)),
                lw=1.5, label=rf"$\omega t = {wt / np.pi:.2g}\pi$" if k in (0, phases - 1) else None)
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel(r"$x/l_c$ (0: Shuttle, 1: subsatellite)")
    ax.set_ylabel(r"$q/A_0$")
    ax.set_title("Eq. 11: the prescribed first transverse mode")
    ax.legend(loc="lower left", fontsize=8)
    return fig
