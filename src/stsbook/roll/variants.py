r"""The two forms of the roll equation, and the one rule that tells them apart.

Eqs. 19-21 give the periodic stiffness :math:`p(\tau) = 4 - B_0\,\Omega\sin\Omega\tau`
(``"consistent"``, the default); Eq. 23 as printed drops the factor :math:`\Omega`,
:math:`p(\tau) = 4 - B_0\sin\Omega\tau` (``"printed-eq23"``). With
:math:`\xi = \Omega\tau/2 - \pi/4` either becomes Mathieu's equation with
:math:`a = 16/\Omega^2` and

.. math::  q = \frac{2 B_0}{\Omega^{p}}, \qquad p = 1 \ (\text{consistent}), \quad
           p = 2 \ (\text{printed Eq. 23}).

Every module that needs :math:`q` or the pump amplitude asks this one, and every public function
that takes a ``variant`` checks it with :func:`check_variant`; it imports nothing from the rest of
the package.
"""
from __future__ import annotations

__all__ = ["VARIANTS", "check_variant", "q_power", "mathieu_q", "pump_amplitude"]

#: The roll equations: Eqs. 19-21 (``"consistent"``), and Eq. 23 as printed.
VARIANTS = ("consistent", "printed-eq23")


def check_variant(variant):
    """Check the name of the roll-equation variant (one of :data:`VARIANTS`).

    Parameters
    ----------
    variant : str
        One of :data:`VARIANTS`: ``"consistent"`` (Eqs. 19-21,
        :math:`q = 2B_0/\\Omega`) or the printed Eq. 23, which drops the factor :math:`\\Omega`.

    Returns
    -------
    str
        ``variant`` unchanged.

    Raises
    ------
    ValueError
        For anything not in ``VARIANTS``.
    """
    if not isinstance(variant, str) or variant not in VARIANTS:
        raise ValueError(f"variant must be one of {', '.join(VARIANTS)} (got {variant!r})")
    return variant


def q_power(variant):
    r"""Exponent :math:`p` of :math:`\Omega` in :math:`q = 2B_0/\Omega^p`: 1 (consistent) or 2 (printed).

    Parameters
    ----------
    variant : {"consistent", "printed-eq23"}
        Which roll equation; validated by the public caller
        (:func:`check_variant`).

    Returns
    -------
    int
    """
    return 1 if variant == "consistent" else 2


def mathieu_q(b0, omega, *, variant):
    r"""Mathieu parameter :math:`q = 2B_0/\Omega^p` of the roll equation (Eqs. 21-23).

    Parameters
    ----------
    b0 : float or ndarray
        :math:`B_0 = 6(A_0/l_c)/(\pi(3m_s/m_t + 1))`.
    omega : float or ndarray
        :math:`\Omega = \omega/\omega_c`, broadcast against ``b0``.
    variant : {"consistent", "printed-eq23"}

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
    variant : {"consistent", "printed-eq23"}

    Returns
    -------
    float or ndarray
        :math:`B_0\Omega` (consistent) or :math:`B_0` (printed Eq. 23).
    """
    return b0 * omega ** (2 - q_power(variant))
