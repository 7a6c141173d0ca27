r"""The two forms of the roll equation, and the one rule that tells them apart.

Eqs. 19-21 give the periodic stiffness :math:`p(\tau) = 4 - B_0\,\Omega\sin\Omega\tau`
(``"eq23-with-omega"``, the default: Eq. 23 with its factor :math:`\Omega` restored); Eq. 23 as
printed drops the factor :math:`\Omega`, :math:`p(\tau) = 4 - B_0\sin\Omega\tau` (``"printed-eq23"``). With
:math:`\xi = \Omega\tau/2 - \pi/4` either becomes Mathieu's equation with
:math:`a = 16/\Omega^2` and

.. math::  q = \frac{2 B_0}{\Omega^{p}}, \qquad p = 1 \ (\text{Eq. 23 with}\ \Omega), \quad
           p = 2 \ (\text{printed Eq. 23}).

Every module that needs :math:`q` or the pump amplitude asks this one, and every public function
that takes a ``variant`` checks it with :func:`check_variant`; it imports nothing from the rest of
the package.

``"consistent"``, the old name of ``"eq23-with-omega"``, is still accepted for one release
(:data:`DEPRECATED_VARIANTS`): :func:`check_variant` maps it to the new name and warns once per
process. "Consistent" now names only the action-reaction-consistent model (:mod:`stsbook.consistent`).
"""
from __future__ import annotations

import warnings

__all__ = ["VARIANTS", "DEPRECATED_VARIANTS", "check_variant", "q_power", "mathieu_q", "pump_amplitude"]

#: The roll equations: Eq. 23 with its factor Omega restored (as Eqs. 19-21 give), and Eq. 23 as printed.
VARIANTS = ("eq23-with-omega", "printed-eq23")

#: Old spellings still accepted for one release: old name -> name in :data:`VARIANTS`.
DEPRECATED_VARIANTS = {"consistent": "eq23-with-omega"}

_Q_POWER = {"eq23-with-omega": 1, "printed-eq23": 2}
_WARNED = set()      # deprecated spellings already warned about in this process


def check_variant(variant):
    """Check the name of the roll-equation variant (one of :data:`VARIANTS`).

    Parameters
    ----------
    variant : str
        One of :data:`VARIANTS`: ``"eq23-with-omega"`` (Eqs. 19-21,
        :math:`q = 2B_0/\\Omega`) or ``"printed-eq23"``, Eq. 23 as printed, which drops the factor
        :math:`\\Omega`. The deprecated ``"consistent"`` (:data:`DEPRECATED_VARIANTS`) is accepted
        as ``"eq23-with-omega"``, with one :class:`DeprecationWarning` per process.

    Returns
    -------
    str
        The name in :data:`VARIANTS`: ``variant`` itself, or the new name of a deprecated spelling.

    Raises
    ------
    ValueError
        For anything else.
    """
    if isinstance(variant, str) and variant in DEPRECATED_VARIANTS:
        new = DEPRECATED_VARIANTS[variant]
        if variant not in _WARNED:
            _WARNED.add(variant)
            warnings.warn(f"variant={variant!r} is deprecated; use variant={new!r} (the same roll equation)",
                          DeprecationWarning, stacklevel=3)
        return new
    if not isinstance(variant, str) or variant not in VARIANTS:
        raise ValueError(f"variant must be one of {', '.join(VARIANTS)} (got {variant!r})")
    return variant


def q_power(variant):
    r"""Exponent :math:`p` of :math:`\Omega` in :math:`q = 2B_0/\Omega^p`: 1 (Eq. 23 with Omega) or 2 (printed).

    Parameters
    ----------
    variant : {"eq23-with-omega", "printed-eq23"}
        Which roll equation, a name in :data:`VARIANTS`, as returned by :func:`check_variant`
        (which the public caller applies first).

    Returns
    -------
    int

    Raises
    ------
    ValueError
        For a name not in :data:`VARIANTS` (also a deprecated spelling not passed through
        :func:`check_variant`).
    """
    try:
        return _Q_POWER[variant]
    except (KeyError, TypeError):
        raise ValueError(f"variant must be one of {', '.join(VARIANTS)} (got {variant!r})") from None


def mathieu_q(b0, omega, *, variant):
    r"""Mathieu parameter :math:`q = 2B_0/\Omega^p` of the roll equation (Eqs. 21-23).

    Parameters
    ----------
    b0 : float or ndarray
        :math:`B_0 = 6(A_0/l_c)/(\pi(3m_s/m_t + 1))`.
    omega : float or ndarray
        :math:`\Omega = \omega/\omega_c`, broadcast against ``b0``.
    variant : {"eq23-with-omega", "printed-eq23"}

    Returns
    -------
    float or ndarray
    """
    return 2.0 * b0 / omega ** q_power(variant)


def pump_amplitude(b0, omega, *, variant):
    r"""Amplitude :math:`B_0\Omega^{2-p}` of :math:`\sin\Omega\tau` in :math:`p(\tau)`.

    .. math::  p(\tau) = 4 - B_0\,\Omega^{2-p}\sin\Omega\tau, \qquad q = 2\,B_0\,\Omega^{2-p}/\Omega^2 .

    Parameters
    ----------
    b0 : float or ndarray
    omega : float or ndarray
    variant : {"eq23-with-omega", "printed-eq23"}

    Returns
    -------
    float or ndarray
        :math:`B_0\Omega` (Eq. 23 with Omega) or :math:`B_0` (printed Eq. 23).
    """
    return b0 * omega ** (2 - q_power(variant))
