r"""Linear normal modes of the lumped-mass chain (:mod:`stsbook.tether.chain`).

About the straight vertical equilibrium at constant length, with link tensions
:math:`T_k = 3\sum_{j\ge k} m_j s_j`, small transverse displacements :math:`w_i` (in plane, along
:math:`-y`, so that the rigid mode :math:`w = \theta s` is the paper's pitch) and :math:`v_i`
(out of plane, along :math:`z`) obey

.. math::

   m_i\ddot w_i = \frac{T_{i+1}(w_{i+1} - w_i) - T_i(w_i - w_{i-1})}{\ell}, \qquad
   m_i\ddot v_i = \frac{T_{i+1}(v_{i+1} - v_i) - T_i(v_i - v_{i-1})}{\ell} - m_i v_i,

:math:`w_0 = v_0 = 0`, :math:`T_{N+1} = 0`: the finite-difference form of the string equation of
:mod:`stsbook.tether.mode_frequencies` with its lumped masses. The Coriolis force of transverse motion points
along the tether and changes the tension at first order, which multiplies the slopes at second order
only, so it drops out here as it does in the continuum.

Two exact properties hold at every :math:`N` (tested): the rigid mode :math:`w_i = s_i` has
:math:`\Omega = \sqrt3` in plane and :math:`2` out of plane, since
:math:`T_{i+1} - T_i = -3m_is_i`; and the first moment :math:`F = \sum m_i s_i w_i` of any
in-plane motion obeys :math:`F'' + 3F = 0`, because the flexible modes are mass-orthogonal to the
rigid one (the discrete form of the consistent theory's hypothesis H2). The flexible frequencies converge to the
continuum ones as :math:`N^{-2}` (second-order lumping; the chapter measures the order).

The symmetric problem :math:`M^{-1/2}KM^{-1/2}` is tridiagonal and solved with
:func:`scipy.linalg.eigh_tridiagonal`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh_tridiagonal

from stsbook import validation as _v
from stsbook.tether.chain import Chain, make_chain
from stsbook.tether.transverse_galerkin import check_plane

__all__ = ["ChainModes", "chain_matrices", "chain_modes", "convergence_order"]


def chain_matrices(chain, plane="in_plane"):
    r"""Mass and stiffness of the linearised chain, :math:`K w = \Omega^2 M w` (module docstring).

    :math:`K_{ii} = (T_i + T_{i+1})/\ell`, :math:`K_{i,i+1} = -T_{i+1}/\ell` with the equilibrium
    tensions of :meth:`stsbook.tether.chain.Chain.equilibrium_tension`; out of plane :math:`K`
    includes :math:`+M` (the :math:`-\omega_c^2 z` restoring force).

    Parameters
    ----------
    chain : Chain
    plane : {"in_plane", "out_of_plane"}

    Returns
    -------
    masses : ndarray (N,)
        Diagonal of :math:`M` (units :math:`m_t`).
    diag : ndarray (N,)
        Diagonal of :math:`K` (units :math:`m_t\omega_c^2`).
    off : ndarray (N - 1,)
        Off-diagonal of :math:`K` (symmetric).
    """
    check_plane(plane)
    t = chain.equilibrium_tension()
    tn = np.append(t[1:], 0.0)
    diag = (t + tn) / chain.link
    off = -t[1:] / chain.link
    if plane == "out_of_plane":
        diag = diag + chain.masses
    return chain.masses.copy(), diag, off


@dataclass(frozen=True)
class ChainModes:
    r"""Normal modes of a chain.

    Attributes
    ----------
    mass_ratio : float
        :math:`m_s/m_t`.
    beads : int
        :math:`N`.
    plane : {"in_plane", "out_of_plane"}
    omega : ndarray (count,)
        :math:`\Omega_k`, ascending (mode 1 is the rigid libration).
    shapes : ndarray (N, count)
        Mass-normalised shapes (:math:`\Phi^T M\Phi = I`), signed so that the first bead moves
        positively.
    masses : ndarray (N,)
        Bead masses (units :math:`m_t`), the weight of the projection.
    """

    mass_ratio: float
    beads: int
    plane: str
    omega: np.ndarray
    shapes: np.ndarray
    masses: np.ndarray

    @property
    def count(self):
        """Number of modes held."""
        return int(self.omega.size)

    def project(self, w):
        r"""Modal amplitudes :math:`\Phi^T M w` of transverse displacements.

        Parameters
        ----------
        w : array_like (..., N)
            Displacements of the beads (units :math:`l_c`), in the plane of these modes.

        Returns
        -------
        ndarray (..., count)
            Amplitudes (units :math:`\sqrt{m_t}\,l_c`, since :math:`\Phi^T M\Phi = I`).
        """
        return np.asarray(w) @ (self.masses[:, None] * self.shapes)

    def as_dict(self):
        """Mass ratio, bead count, plane and frequencies (JSON-ready; no shapes).

        Returns
        -------
        dict
        """
        return {"mass_ratio": self.mass_ratio, "beads": self.beads, "plane": self.plane,
                "omega": self.omega.tolist()}


def chain_modes(mass_ratio, *, beads=20, count=4, plane="in_plane"):
    r"""The first ``count`` normal modes of the lumped-mass chain about its straight vertical equilibrium.

    Parameters
    ----------
    mass_ratio : float or Chain
        :math:`m_s/m_t`, or a ready :class:`~stsbook.tether.chain.Chain` (then ``beads`` is ignored).
    beads : int
        :math:`N`, 2 to :data:`stsbook.tether.chain.MAX_BEADS`.
    count : int
        Number of modes, 1 to :math:`N`.
    plane : {"in_plane", "out_of_plane"}

    Returns
    -------
    ChainModes
        Frequencies :math:`\Omega_k = \omega_k/\omega_c`; mode 1 is the rigid libration
        (:math:`\sqrt3` in plane, 2 out of plane).

    Raises
    ------
    ValueError
        For parameters out of range.
    """
    chain = mass_ratio if isinstance(mass_ratio, Chain) else make_chain(mass_ratio, beads=beads)
    count = _v.check_order(count, "count", 1, chain.beads)
    m, diag, off = chain_matrices(chain, plane)
    root = np.sqrt(m)
    d = diag / m
    e = off / (root[:-1] * root[1:])
    lam, vec = eigh_tridiagonal(d, e, select="i", select_range=(0, count - 1))
    shapes = vec / root[:, None]
    shapes *= np.sign(shapes[0])[None, :]
    return ChainModes(chain.mass_ratio, chain.beads, plane, np.sqrt(lam), shapes, chain.masses)


def convergence_order(beads, errors):
    r"""Convergence order: the least-squares slope :math:`p` of :math:`\log|e| = c - p\log N`.

    Parameters
    ----------
    beads : array_like
        Bead counts :math:`N`.
    errors : array_like
        Errors :math:`e` at those counts (nonzero; the sign is ignored).

    Returns
    -------
    float
        :math:`p` (2 for the lumped chain's flexible frequencies).
    """
    n = np.log(np.asarray(beads, dtype=float))
    e = np.log(np.abs(np.asarray(errors, dtype=float)))
    return float(-np.polyfit(n, e, 1)[0])
