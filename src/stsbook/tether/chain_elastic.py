r"""The free chain with elastic links, for comparison with the inextensible chain of :mod:`stsbook.tether.chain`.

The inextensible links of :mod:`stsbook.tether.chain` are the :math:`EA \to \infty` limit of these; with a
realistic :math:`EA` the links carry axial waves :math:`\sqrt{EA/T}` times faster than the transverse
motion, which is what makes a naive explicit run slow (``benchmarks/bench_tether.py``). Same units,
frame and state layout as :mod:`stsbook.tether.chain`.
"""
from __future__ import annotations

import numpy as np

from stsbook import validation as _v
from stsbook.tether.chain import _ZERO3, _links, hill_acceleration

__all__ = ["spring_rhs"]


def spring_rhs(chain, stiffness, damping=0.0):
    r"""Right-hand side of the same chain with elastic links (tension only), for comparison.

    Link :math:`k` pulls with :math:`T_k = EA\,\max(0, (|\mathbf d_k| - \ell_k)/\ell_k)
    + c\,\dot{|\mathbf d_k|}/\ell_k` (the damping acting only while taut), ``stiffness`` being
    :math:`EA/(m_t l_c\omega_c^2)`. The unstretched lengths are shortened so that the
    equilibrium tension stretches them to exactly :math:`1/N` (constant length, fixed
    attachment). Same state layout as :func:`stsbook.tether.chain.constraint_rhs` (the last two entries stay
    constant).

    Parameters
    ----------
    chain : Chain
    stiffness : float
        :math:`EA/(m_t l_c\omega_c^2) > 0`.
    damping : float
        :math:`c \ge 0`, internal damping in units of :math:`m_t l_c\omega_c` (tension per unit strain rate).

    Returns
    -------
    callable
        ``rhs(tau, y) -> dy/dtau``.

    Raises
    ------
    ValueError
        For a non-positive stiffness or a negative damping.
    """
    ea = _v.check_positive(stiffness, "stiffness", "EA / (mt lc wc^2)")
    c = _v.check_nonnegative(damping, "damping", "internal damping")
    n = chain.beads
    rest = chain.link / (1.0 + chain.equilibrium_tension() / ea)
    inv_m = 1.0 / chain.masses

    def rhs(tau, y):
        r = y[:3 * n].reshape(n, 3)
        v = y[3 * n:6 * n].reshape(n, 3)
        d, dv = _links(r, v, _ZERO3, _ZERO3)
        length = np.sqrt(np.einsum("ij,ij->i", d, d))
        rate = np.einsum("ij,ij->i", d, dv) / length
        strain = length / rest - 1.0
        taut = strain > 0.0
        t = np.where(taut, ea * strain + c * rate / rest, 0.0)
        f = (t / length)[:, None] * d
        acc = hill_acceleration(r, v)
        acc -= f * inv_m[:, None]
        acc[:-1] += f[1:] * inv_m[:-1, None]
        out = np.zeros_like(y)
        out[:3 * n] = y[3 * n:6 * n]
        out[3 * n:6 * n] = acc.ravel()
        return out

    return rhs
