r"""Linearisation of the derived equations about the local vertical (the paper's Eqs. 17-19).

The first-order expansion of :func:`stsbook.model.derivation.newton_euler`'s equations in
:math:`\epsilon = (l - l_c)/l_c`, :math:`\theta`, :math:`\phi` and their rates, normalised like
Eqs. 17-19, and the periodic roll stiffness it contains.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from stsbook.model import derivation_cache
from stsbook.model.choices import CONSISTENT
from stsbook.model.derivation import newton_euler
from stsbook.model.equations import LinearEquations
from stsbook.model.symbols import S

__all__ = ["linearize", "roll_coefficient", "consistent_roll_coefficient"]


def linearize(eom=None, fresh=False):
    r"""First-order expansion about the local vertical (the paper's Eqs. 17-19).

    Each equation :math:`E(\mathbf z)` in the jet variables :math:`\mathbf z` becomes
    :math:`E(\mathbf z^*) + \sum_k \partial E/\partial z_k|_{\mathbf z^*}\,\delta z_k` about
    :math:`\mathbf z^* = (l = l_c, \text{everything else } 0)`, with :math:`\delta l = l_c\epsilon`,
    :math:`\delta\dot l = l_c\omega_c\epsilon'`, :math:`\delta\dot\theta = \omega_c\theta'`, ...
    (:math:`d/dt = \omega_c\,d/d\tau`), then :math:`\omega = \Omega\omega_c`, :math:`A_0 = a\,l_c`.
    Products of :math:`A_0` with a state variable are kept, as in the paper.

    Parameters
    ----------
    eom : stsbook.model.equations.EquationsOfMotion, optional
        The nonlinear equations; default :func:`~stsbook.model.derivation.newton_euler` of the
        consistent model.
    fresh : bool, optional
        False (default): return the committed cache's linearisation when ``eom`` is the cached
        derivation of its choices; True: always expand (and derive ``eom`` afresh if it is None).

    Returns
    -------
    stsbook.model.equations.LinearEquations
        Length, pitch and roll normalised like Eqs. 17, 18 and 19 (dimensionless, in
        :math:`\tau`), each coefficient simplified.
    """
    if eom is None:
        eom = newton_euler(CONSISTENT, fresh=fresh)
    if not fresh:
        cached = derivation_cache.from_cache(eom.choices)
        if cached is not None and cached[0].as_tuple() == eom.as_tuple():
            return cached[1]
    return _linearize(eom)


@lru_cache(maxsize=None)
def _linearize(eom):
    wc, lc = S.wc, S.lc
    at_rest = {S.l: lc, S.l1: 0, S.l2: 0, S.th: 0, S.th1: 0, S.th2: 0,
               S.ph: 0, S.ph1: 0, S.ph2: 0}
    delta = {S.l: lc * S.eps, S.l1: lc * wc * S.eps1, S.l2: lc * wc ** 2 * S.eps2,
             S.th: S.lth, S.th1: wc * S.lth1, S.th2: wc ** 2 * S.lth2,
             S.ph: S.lph, S.ph1: wc * S.lph1, S.ph2: wc ** 2 * S.lph2}
    scale = {S.w: S.Omega * wc, S.A0: S.a * lc, S.t: S.tau / wc}

    def lin(e, norm):
        out = e.subs(at_rest)
        for z, dz in delta.items():
            out += sp.diff(e, z).subs(at_rest) * dz
        return _tidy(sp.expand(out.subs(scale) / norm))

    return LinearEquations(lin(eom.length, lc * wc ** 2 * (S.ms + S.mt)),
                           lin(eom.pitch, lc ** 2 * wc ** 2),
                           lin(eom.roll, (S.ms + S.mt / 3) * lc ** 2 * wc ** 2))


def _tidy(expr):
    """Collect a linear equation on its state variables and trig factors; simplify each coefficient."""
    state = [S.eps, S.eps1, S.eps2, S.lth, S.lth1, S.lth2, S.lph, S.lph1, S.lph2]
    harmonics = [sp.sin(S.Omega * S.tau), sp.cos(S.Omega * S.tau)]
    groups = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        key = tuple(v for v in state + harmonics if term.has(v))
        coeff = term
        for v in key:
            coeff = coeff / v
        groups[key] = groups.get(key, 0) + coeff
    res = 0
    for key, coeff in groups.items():
        c = sp.factor(sp.cancel(coeff))
        if c != 0:
            res += c * sp.Mul(*key)
    return res


def roll_coefficient(lin=None):
    r"""The periodic stiffness :math:`p(\tau)` of the derived linear roll equation.

    The derived roll equation is :math:`\phi'' + p(\tau)\phi = C_z/((m_s + m_t/3)l_c^2\omega_c^2)`.
    At first order this is :math:`4 - B_0\Omega\sin\Omega\tau` (Eqs. 19-21) for every modelling
    choice.

    Parameters
    ----------
    lin : stsbook.model.equations.LinearEquations, optional
        Linear equations (default :func:`linearize` of the consistent model).

    Returns
    -------
    sympy expression
        :math:`p(\tau)` in terms of ``S.tau, S.Omega, S.a`` (:math:`A_0/l_c`) and the masses.

    Raises
    ------
    RuntimeError
        If the roll equation is not of that form: its :math:`\phi''` coefficient is not 1, or it
        has a term in :math:`\phi'` or a coupling to pitch or length.
    """
    lin = lin or linearize()
    roll = sp.expand(lin.roll)
    if sp.simplify(roll.coeff(S.lph2) - 1) != 0:
        raise RuntimeError("roll equation is not normalised")
    p = sp.simplify(roll.coeff(S.lph))
    rest = sp.simplify(roll - roll.coeff(S.lph2) * S.lph2 - roll.coeff(S.lph) * S.lph)
    if rest != 0:
        raise RuntimeError(f"roll equation has extra terms: {rest}")
    return p


def consistent_roll_coefficient():
    r"""The roll stiffness the Floquet engine integrates (``stsbook.roll.equation``, variant ``"eq23-with-omega"``).

    .. math:: p(\tau) = 4 - B_0\,\Omega\sin\Omega\tau, \qquad B_0 = \frac{6(A_0/l_c)}{\pi(3m_s/m_t + 1)} .

    Written from Eqs. 19-21, independently of the derivation, so that :func:`roll_coefficient`
    can be compared with it.

    Returns
    -------
    sympy expression
        :math:`p(\tau)` in ``S.tau, S.Omega, S.a`` and the masses.
    """
    B0 = 6 * S.a / (sp.pi * (3 * S.ms / S.mt + 1))
    return 4 - B0 * S.Omega * sp.sin(S.Omega * S.tau)
