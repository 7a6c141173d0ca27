import numpy as np
import pytest
from scipy.integrate import solve_ivp

from stsbook.figures.web import PHONE_ENV


@pytest.fixture(autouse=True)
def book_build_renderings(monkeypatch):
    """Figures and explorers as the book build makes them: with their phone renderings.

    (Jupyter and nbval make the wide ones only; a test of that unsets the variable itself.)"""
    monkeypatch.setenv(PHONE_ENV, "1")


def _rhs(a, q):
    def f(x, y):
        k = a - 2.0 * q * np.cos(2.0 * x)
        return [y[1], -k * y[0], y[3], -k * y[2]]
    return f


@pytest.fixture
def mathieu_trace_direct():
    """Independent reference: full-period monodromy trace of Mathieu's equation by DOP853."""
    def trace(a, q):
        s = solve_ivp(_rhs(a, q), (0.0, np.pi), [1, 0, 0, 1], method="DOP853", rtol=1e-13, atol=1e-15)
        y = s.y[:, -1]
        return y[0] + y[3]
    return trace
