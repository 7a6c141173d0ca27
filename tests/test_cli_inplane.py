"""The CLI contract of `stsbook inplane` (run in this process by `cli_runner.run_cli`)."""
import json
import math

import numpy as np
import pytest
from cli_runner import run_cli
from scipy.linalg import eigvals, solve_continuous_are


def run(*args):
    return run_cli("inplane", *args)


def rigid(mu):
    m1, m2 = (mu + 0.5) / (mu + 1), (2 * mu + 1) / (mu + 1 / 3)
    A = np.array([[0, 1, 0, 0], [3 * m1, 0, 0, -2 * m1], [0, 0, 0, 1], [0, m2, -3, 0.0]])
    B = np.array([[0], [1.0], [0], [0]])
    return A, B


def multipliers(d):
    return np.array([complex(*m) for m in d["multipliers"]])


def test_json_contract_ref4_at_zero_amplitude():
    mu, omega = 2.0, 3.0
    rc, out, err = run("--omega", str(omega), "--mass-ratio", str(mu), "--amplitude", "0", "--json")
    assert rc == 0, err
    d = json.loads(out)
    for key in ("multipliers", "stable", "e_folding_orbits"):
        assert key in d
    assert len(d["multipliers"]) == 4 and all(len(m) == 2 for m in d["multipliers"])
    # reference: LQR with Q = I, R = 1 solved here, then exp(lambda T)
    A, B = rigid(mu)
    P = solve_continuous_are(A, B, np.eye(4), np.eye(1))
    K = (B.T @ P).ravel()
    assert d["gains"] == pytest.approx(K, rel=1e-9)
    lam = eigvals(A - B @ K[None, :])
    ref = np.exp(lam * 2 * math.pi / omega)
    got = multipliers(d)
    assert np.sort(np.abs(got)) == pytest.approx(np.sort(np.abs(ref)), abs=1e-9)
    assert np.poly(got).real == pytest.approx(np.poly(ref).real, abs=1e-9)
    assert d["stable"] is True and d["e_folding_orbits"] is None


def test_custom_gains_unstable_constant_tension():
    # gains 0: constant tension, the length runs away at the real root of the open-loop matrix
    mu, omega = 0.5, 2.0
    rc, out, err = run("--omega", str(omega), "--mass-ratio", str(mu), "--amplitude", "0",
                       "--gains", "0,0,0,0", "--json")
    assert rc == 0, err
    d = json.loads(out)
    A, _ = rigid(mu)
    sigma = max(eigvals(A).real)
    assert d["stable"] is False
    assert d["e_folding_orbits"] == pytest.approx(1 / (2 * math.pi * sigma), rel=1e-9)
    assert max(d["moduli"]) == pytest.approx(math.exp(sigma * 2 * math.pi / omega), rel=1e-9)


def test_rupp_and_parametric_instability():
    rc, out, err = run("--omega", "5.3", "--mass-ratio", "0", "--amplitude", "0.3", "--law", "ref4",
                       "--json")
    d = json.loads(out)
    assert rc == 0 and d["stable"] is False
    top = max(d["moduli"])
    assert d["e_folding_orbits"] == pytest.approx(1 / (2 * math.pi * math.log(top) / (2 * math.pi / 5.3)))
    rc, out, err = run("--omega", "3", "--mass-ratio", "2", "--amplitude", "0.01", "--law", "rupp",
                       "--json")
    d = json.loads(out)
    assert rc == 0 and d["stable"] is True and d["gains"][2:] == [0.0, 0.0]


def test_text_output():
    rc, out, err = run("--omega", "3", "--mass-ratio", "2", "--amplitude", "0.01")
    assert rc == 0 and "STABLE" in out
    assert sum(line.startswith("  multiplier") for line in out.splitlines()) == 4


@pytest.mark.parametrize("args,word", [
    (("--omega", "0", "--mass-ratio", "2", "--amplitude", "0.01"), "omega"),
    (("--omega", "1", "--mass-ratio", "-1", "--amplitude", "0.01"), "--mass-ratio"),
    (("--omega", "1", "--mass-ratio", "2", "--amplitude", "1.5"), "amplitude"),
    (("--omega", "1", "--mass-ratio", "0", "--amplitude", "0.7"), "amplitude"),
    (("--omega", "1", "--mass-ratio", "2", "--amplitude", "0.1", "--gains", "1,2"), "--gains"),
    (("--omega", "1", "--mass-ratio", "2", "--amplitude", "0.1", "--gains", "1,2,x,4"), "--gains"),
    (("--omega", "1", "--mass-ratio", "2", "--amplitude", "0.1", "--law", "pid"), "--law"),
    (("--omega", "nan", "--mass-ratio", "2", "--amplitude", "0.1"), "omega"),
])
def test_bad_input_one_line_exit_2(args, word):
    rc, out, err = run(*args)
    assert rc == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and word in err
