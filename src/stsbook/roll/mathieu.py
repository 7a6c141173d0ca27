r"""Mathieu's equation by Hill's method: characteristic values and the Floquet discriminant.

Canonical form (the paper's Eq. 22):

.. math::  y'' + (a - 2q\cos 2\xi)\,y = 0, \qquad \text{period } \pi .

Writing :math:`y = \sum_m b_m e^{i m \xi}` turns it into a tridiagonal
linear system. Splitting by parity gives four symmetric tridiagonal
blocks, one per family of periodic solutions:

=========  ==================  ===========================  ===============
block      basis               diagonal                     zeros in ``a``
=========  ==================  ===========================  ===============
``"ce0"``  cos 2k xi, k >= 0   (2k)^2, first off-diag sqrt2  a_0, a_2, a_4...
``"se0"``  sin 2k xi, k >= 1   (2k)^2                        b_2, b_4, ...
``"ce1"``  cos (2k+1) xi       (2k+1)^2, entry (0,0) 1 + q   a_1, a_3, ...
``"se1"``  sin (2k+1) xi       (2k+1)^2, entry (0,0) 1 - q   b_1, b_3, ...
=========  ==================  ===========================  ===============

:func:`characteristic_value` returns the eigenvalues of these blocks
(:math:`a_n(q)`, :math:`b_n(q)`, the tongue edges of the Ince-Strutt chart);
:func:`ince_strutt_curves` samples them over :math:`q` for the chart
(:class:`CharacteristicCurves`).

:func:`discriminant` evaluates the Floquet discriminant
:math:`\Delta = \mathrm{tr}\,Z(\pi)` through Hill's determinant
(Whittaker & Watson, Sec. 19.42), in the factored form

.. math::

   \Delta - 2 = \pi^2\, D_{ce0}(a)\, D_{se0}(a), \qquad
   \Delta + 2 = 4\, D_{ce1}(a)\, D_{se1}(a),

where each :math:`D` is the block's characteristic polynomial normalised by
its diagonal at :math:`a = 0`. The two products are the Hill-determinant
counterparts of the half-period identities
:math:`\Delta - 2 = 4 y_1'(\pi/2) y_2(\pi/2)` and
:math:`\Delta + 2 = 4 y_1(\pi/2) y_2'(\pi/2)`: each factor vanishes on one
tongue edge, so inside a tongue of width :math:`10^{-6}` each factor is
about :math:`10^{-6}` with full relative precision and their product keeps
its digits even when :math:`\Delta - 2 \approx 10^{-12}`. This is what makes
e-folding times deep inside the narrow higher-order tongues accurate.

The recurrences are plain array arithmetic and so evaluate millions of
:math:`(a, q)` points at once (the stability charts).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigvalsh_tridiagonal
from scipy.special import zeta

from stsbook import validation as _v
from stsbook.results import Result

__all__ = ["CharacteristicCurves", "characteristic_value", "characteristic_curves",
           "ince_strutt_curves", "discriminant", "hill_size", "tongue_width_asymptotic", "BLOCKS",
           "MAX_CURVE_POINTS"]

BLOCKS = ("ce0", "se0", "ce1", "se1")

#: Most :math:`q` samples :func:`ince_strutt_curves` takes (each costs 2 ``orders`` eigenvalues).
MAX_CURVE_POINTS = 10_000

#: Number of terms beyond the last one summed explicitly in the tail correction.
_TAIL_TERMS = 2000


def hill_size(a, q):
    r"""Truncation order N for Hill's recurrences at the largest ``a`` and ``|q|``.

    The first neglected coupling is :math:`q^2/(d_{N+1} d_N)`; the leading part of
    the rest is added back analytically (see :func:`discriminant`), so what is
    left is :math:`O(q^4/N^7)`, below 1e-16 relative for this choice.

    Parameters
    ----------
    a, q : float or array_like
        Mathieu parameters; only the largest :math:`|a|` and :math:`|q|` matter.

    Returns
    -------
    int
        :math:`N = \lceil \sqrt{a}/2 + 12 + 6|q|^{0.6} \rceil`.
    """
    a = float(np.max(np.abs(a)))
    q = float(np.max(np.abs(q)))
    x = np.sqrt(a) / 2.0
    return int(np.ceil(x + 12 + 6.0 * q ** 0.6))


def _diagonal(block, k):
    """The a = 0 diagonal d_k of a block (k = 0, 1, ...)."""
    if block == "ce0":
        return (2.0 * k) ** 2
    if block == "se0":
        return (2.0 * (k + 1)) ** 2
    return (2.0 * k + 1) ** 2


def characteristic_value(n, q, kind="a", size=None):
    r"""Mathieu characteristic value :math:`a_n(q)` or :math:`b_n(q)`.

    Parameters
    ----------
    n : int
        Order; ``n >= 0`` for ``kind="a"``, ``n >= 1`` for ``kind="b"``.
    q : float
        Mathieu parameter.
    kind : {"a", "b"}
        ``"a"`` for even solutions :math:`ce_n`, ``"b"`` for odd :math:`se_n`.
    size : int, optional
        Size of the truncated Hill block (default: :func:`hill_size` at :math:`a = n^2 + 2|q|`,
        plus a margin for the order).

    Returns
    -------
    float
        The eigenvalue of the corresponding Hill block; for small ``q``,
        :math:`a_1 \approx 1 + q`, :math:`b_1 \approx 1 - q`,
        :math:`a_2 \approx 4 + 5q^2/12`, :math:`b_2 \approx 4 - q^2/12`.

    Raises
    ------
    ValueError
        For an unknown ``kind`` or an ``n`` that is not a whole number from 0 (``"a"``) or 1
        (``"b"``) to :data:`stsbook.validation.ORDER_MAX`.
    """
    if kind not in ("a", "b"):
        raise ValueError(f"kind must be 'a' or 'b' (got {kind!r})")
    n = _v.check_order(n, "n (order)", lo=0 if kind == "a" else 1)
    q = float(q)
    if size is None:
        size = hill_size(n * n + 2 * abs(q), q) + n // 2 + 2
    if n % 2 == 0:
        block = "ce0" if kind == "a" else "se0"
        index = n // 2 if kind == "a" else n // 2 - 1
    else:
        block = "ce1" if kind == "a" else "se1"
        index = (n - 1) // 2
    k = np.arange(size)
    d = _diagonal(block, k).astype(float)
    e = np.full(size - 1, q)
    if block == "ce0":
        e[0] = np.sqrt(2.0) * q
    elif block == "ce1":
        d[0] += q
    elif block == "se1":
        d[0] -= q
    w = eigvalsh_tridiagonal(d, e, select="i", select_range=(index, index))
    return float(w[0])


@functools.lru_cache(maxsize=16)
def characteristic_curves(q_max, orders, points):
    r"""The Ince-Strutt chart's edges: :math:`a_n(q)`, :math:`n = 0..` ``orders``, and :math:`b_n(q)`, :math:`n = 1..` ``orders``.

    Parameters
    ----------
    q_max : float
        Curves on :math:`q \in [0, q_{max}]`.
    orders : int
        Highest order :math:`n`.
    points : int
        Number of :math:`q` samples.

    Returns
    -------
    (q, a, b) : (ndarray, dict, dict)
        The samples and ``{n: a_n(q)}``, ``{n: b_n(q)}`` (cached; do not modify).
    """
    qs = np.linspace(0, q_max, points)
    an = {n: np.array([characteristic_value(n, q, "a") for q in qs]) for n in range(0, orders + 1)}
    bn = {n: np.array([characteristic_value(n, q, "b") for q in qs]) for n in range(1, orders + 1)}
    return qs, an, bn


@dataclass(frozen=True)
class CharacteristicCurves(Result):
    r"""Mathieu's characteristic values sampled over :math:`q`: the edges of the Ince-Strutt chart.

    Between :math:`b_n(q)` and :math:`a_n(q)` lies the instability tongue of order :math:`n`
    (and below :math:`a_0(q)` the region that is unstable for every :math:`q`).

    Attributes
    ----------
    q : ndarray (points,)
        The samples, ``linspace(0, q_max, points)``.
    a : ndarray (orders + 1, points)
        Row :math:`n`: :math:`a_n(q)`, :math:`n = 0, \dots,` ``orders``.
    b : ndarray (orders + 1, points)
        Row :math:`n`: :math:`b_n(q)`, :math:`n = 1, \dots,` ``orders``; row 0 is NaN (there
        is no :math:`b_0`), so that ``b[n]`` and ``a[n]`` are the edges of tongue :math:`n`.
    """

    q: np.ndarray
    a: np.ndarray
    b: np.ndarray

    _json_extra = ("orders", "q_max")
    _json_series = ("q", "a", "b")

    @property
    def orders(self):
        """Highest order :math:`n` sampled (``len(a) - 1``)."""
        return self.a.shape[0] - 1

    @property
    def q_max(self):
        """Right end of the samples (``q[-1]``)."""
        return float(self.q[-1])


def ince_strutt_curves(q_max, *, orders=6, points=121):
    r"""The Ince-Strutt chart's edges :math:`a_n(q)`, :math:`b_n(q)` on :math:`q \in [0, q_{max}]`.

    Parameters
    ----------
    q_max : float
        Right end of the samples (> 0).
    orders : int
        Highest order :math:`n` (1 to :data:`stsbook.validation.ORDER_MAX`).
    points : int
        Number of :math:`q` samples (2 to :data:`MAX_CURVE_POINTS`).

    Returns
    -------
    CharacteristicCurves
        :func:`characteristic_value` at each sample (through the cache of
        :func:`characteristic_curves`), as read-only arrays.

    Raises
    ------
    ValueError
        For a ``q_max`` that is not a finite number > 0, or an ``orders`` or ``points`` out of
        range.
    """
    q_max = _v.check_positive(q_max, "q_max", "largest Mathieu q")
    orders = _v.check_order(orders, "orders")
    points = _v.check_order(points, "points", 2, MAX_CURVE_POINTS)
    qs, an, bn = characteristic_curves(q_max, orders, points)
    b = np.vstack([np.full(points, np.nan)] + [bn[n] for n in range(1, orders + 1)])
    arrays = (np.array(qs), np.vstack([an[n] for n in range(orders + 1)]), b)
    for x in arrays:
        x.flags.writeable = False
    return CharacteristicCurves(*arrays)


def _block_polynomial(block, a, q2, N, plus_q=None):
    """Normalised characteristic polynomial of a Hill block, truncated at index N,
    with the leading effect of the neglected rows added back.

    Returns ``(p_N, log_correction)``; the block's normalised determinant is
    ``p_N * exp(log_correction) * tail(a)`` where tail(a) is the q = 0 product
    over the neglected diagonal factors.
    """
    d0 = _diagonal(block, 0)
    if block == "ce0":
        p_prev = np.ones_like(a)
        p = -a + 0.0 * q2  # d0 = 0: row 0 is not normalised
    elif block == "se0":
        p_prev = np.ones_like(a)
        p = (1.0 - a / d0) + 0.0 * q2
    else:
        p_prev = np.ones_like(a)
        p = 1.0 - a + plus_q
    for k in range(1, N + 1):
        dk = _diagonal(block, k)
        dkm = _diagonal(block, k - 1)
        if block == "ce0":
            c = (2.0 if k == 1 else 1.0) / (dk * (dkm if k > 1 else 1.0))
        else:
            c = 1.0 / (dk * dkm)
        p, p_prev = (1.0 - a / dk) * p - (c * q2) * p_prev, p
    # Tail: rows N+1, N+2, ... multiply the determinant by prod_k (1 - eps_k), where
    # rho_k = p_k/p_{k-1} = (1 - a/d_k)(1 - eps_k), eps_k = g_k/(1 - eps_{k-1}) and
    # g_k = q^2/((d_k - a)(d_{k-1} - a)).  Row N+1 is applied exactly, as one more step of
    # the recurrence (additive, so no division by p_N, which may vanish); the rest is summed
    # to second order in q^2, leaving O(q^6/N^11).  d_N > a always holds (N > sqrt(a)/2).
    dN1, dN = _diagonal(block, N + 1), _diagonal(block, N)
    p = p - (q2 / (dN1 * dN)) * p_prev / (1.0 - a / dN1)
    eps1 = q2 / ((dN1 - a) * (dN - a))
    k = np.arange(N + 2, N + 2 + _TAIL_TERMS, dtype=float)
    a_col = np.asarray(a)[..., None]
    h = 1.0 / ((_diagonal(block, k) - a_col) * (_diagonal(block, k - 1) - a_col))
    kend = N + 2 + _TAIL_TERMS
    # Remaining sum: 1/(d_k d_{k-1}) ~ 1/(16 (k - c)^4), c the block's offset; the
    # midpoint rule gives sum_{k >= kend} ~ 1/(48 (kend - 1/2 - c)^3).
    c = {"ce0": 0.5, "se0": -0.5}.get(block, 0.0)
    g1 = np.sum(h, axis=-1) + 1.0 / (48.0 * (kend - 0.5 - c) ** 3)
    g2 = np.sum(h[..., 1:] * h[..., :-1], axis=-1) + 0.5 * np.sum(h * h, axis=-1)
    log_corr = -q2 * g1 - q2 * h[..., 0] * eps1 - q2 * q2 * g2
    return p, log_corr


def _log_tail(block, a, N):
    """log of prod_{k > N} (1 - a/d_k) for a block.

    Direct sum of ``log1p`` over the next ``_TAIL_TERMS`` factors, then the Hurwitz-zeta
    series ``-sum_j x^(2j)/j * zeta(2j, m0)`` for the rest (it converges fast because
    x/m0 < 1/2 there). Differences of ``gammaln`` would lose ~1e-13 to cancellation.
    """
    x2 = np.asarray(a, dtype=float) / 4.0  # x^2 with x = sqrt(a)/2
    if block in ("ce0", "se0"):
        # d_k = (2m)^2: prod_{m > M} (1 - x^2/m^2), m = M+1, M+2, ...
        m_first = (N if block == "ce0" else N + 1) + 1.0
    else:
        # d_k = (2k+1)^2: prod_{k > N} (1 - x^2/(k + 1/2)^2)
        m_first = N + 1.5
    m = m_first + np.arange(_TAIL_TERMS, dtype=float)
    total = np.sum(np.log1p(-x2[..., None] / m ** 2), axis=-1)
    m0 = m_first + _TAIL_TERMS
    ratio = np.max(x2) / m0 ** 2
    j = 1
    term_scale = 1.0
    while True:
        term = -(x2 ** j) / j * zeta(2.0 * j, m0)
        total = total + term
        term_scale *= ratio
        if term_scale < 1e-18 or j > 200:
            break
        j += 1
    return total


def discriminant(a, q, N=None, which="both"):
    r"""Floquet discriminant of Mathieu's equation in the factored, cancellation-free form.

    Parameters
    ----------
    a, q : float or ndarray
        Mathieu parameters (broadcast together).
    N : int, optional
        Truncation order; default :func:`hill_size`.
    which : {"both", "even", "odd"}
        Compute :math:`\Delta - 2` (``"even"``), :math:`\Delta + 2` (``"odd"``) or both.

    Returns
    -------
    (dm2, dp2) : tuple of ndarray
        :math:`\Delta - 2` and :math:`\Delta + 2` (``None`` for the one not asked for),
        :math:`\Delta = \mathrm{tr}\,Z(\pi)` being the monodromy trace over one period.
        Unstable when ``dm2 > 0`` (trace > 2) or ``dp2 < 0`` (trace < -2).
    """
    # a and q are NOT broadcast up front: the tail sums depend on a alone, and a
    # chart passes a as one row (per Omega) against a full grid of q.
    a = np.asarray(a, dtype=float)
    q = np.asarray(q, dtype=float)
    if a.size == 0 or q.size == 0:
        raise ValueError("a and q must not be empty")
    if N is None:
        N = hill_size(a, q)
    q2 = q * q
    x_max = np.sqrt(np.max(a)) / 2.0
    if N < x_max + 1:
        raise ValueError(f"N (Hill truncation) must exceed sqrt(a)/2 + 1 = {x_max + 1:.1f} (got {N})")
    if which not in ("both", "even", "odd"):
        raise ValueError(f"which must be 'both', 'even' or 'odd' (got {which!r})")
    if np.any(a < 0):
        raise ValueError("a (Mathieu parameter) must be >= 0 here")
    dm2 = dp2 = None
    if which in ("both", "even"):
        pc, lc = _block_polynomial("ce0", a, q2, N)
        ps, ls = _block_polynomial("se0", a, q2, N - 1)
        log_scale = lc + ls + _log_tail("ce0", a, N) + _log_tail("se0", a, N - 1)
        dm2 = np.pi ** 2 * pc * ps * np.exp(log_scale)
    if which in ("both", "odd"):
        pc, lc = _block_polynomial("ce1", a, q2, N, plus_q=q)
        ps, ls = _block_polynomial("se1", a, q2, N, plus_q=-q)
        log_scale = lc + ls + 2 * _log_tail("ce1", a, N)
        dp2 = 4.0 * pc * ps * np.exp(log_scale)
    return dm2, dp2


def tongue_width_asymptotic(order, q):
    r"""Small-:math:`q` width of tongue ``n`` in :math:`a` (McLachlan; Abramowitz & Stegun 20.2.31).

    .. math::  a_n - b_n \approx \frac{2\,q^n}{\left[2^{n-1}(n-1)!\right]^2} .

    Parameters
    ----------
    order : int
        Tongue order :math:`n \ge 1`.
    q : float or ndarray
        Mathieu parameter (small).

    Returns
    -------
    float or ndarray
        :math:`a_n(q) - b_n(q)` to leading order in :math:`q`.

    Raises
    ------
    ValueError
        If ``order`` is not a whole number from 1 to :data:`stsbook.validation.ORDER_MAX`.
    """
    from math import factorial

    n = _v.check_order(order, "order")
    return 2.0 * np.asarray(q, dtype=float) ** n / (2.0 ** (n - 1) * factorial(n - 1)) ** 2
