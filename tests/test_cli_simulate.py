"""`stsbook simulate`: JSON contract against independent solutions, output files, bad input (exit 2)."""
import json
import math

import numpy as np
import pytest
from cli_runner import run_cli, run_process
from scipy.integrate import solve_ivp


BASE = ["simulate", "--omega", "4", "--mass-ratio", "0.01", "--amplitude", "0.2"]


def _direct(omega, mu, amp, phi0, orbits, forcing=None):
    """Independent integration of Eq. 19 (own right-hand side, tight tolerances)."""
    B0 = 6 * amp / (math.pi * (3 * mu + 1))
    f = forcing or (lambda t: 0.0)
    tau = np.linspace(0, 2 * math.pi * orbits, int(orbits * 400) + 1)
    sol = solve_ivp(lambda t, y: [y[1], -(4 - B0 * omega * math.sin(omega * t)) * y[0] + f(t)],
                    (0, tau[-1]), [phi0, 0.0], t_eval=tau, method="LSODA", rtol=1e-11, atol=1e-13)
    return tau / (2 * math.pi), sol.y[0]


def test_issue_command_line_json_keys_and_values():
    rc, out, err = run_cli(*BASE, "--orbits", "20", "--phi0-deg", "0.02", "--json")
    assert rc == 0, err
    d = json.loads(out)
    for key in ("max_roll_deg", "final_roll_deg", "orbits_to_1deg"):
        assert key in d
    orb, phi = _direct(4.0, 0.01, 0.2, 0.02, 20)
    assert d["max_roll_deg"] == pytest.approx(np.max(np.abs(phi)), rel=1e-5)
    assert d["final_roll_deg"] == pytest.approx(phi[-1], rel=1e-5)
    first = orb[np.flatnonzero(np.abs(phi) >= 1.0)[0]]
    assert d["orbits_to_1deg"] == pytest.approx(first, abs=2e-3)


def test_atmosphere_run_with_parametric_term_off_matches_closed_form():
    """A0/lc = 0: phi = phi_p + (phi0 - phi_p(0)) cos 2 tau - phi_p'(0)/2 sin 2 tau, harmonic by harmonic."""
    from stsbook.environment.atmosphere import PAPER_DRAG
    from stsbook.environment.forced_roll import fig4_forcing

    rc, out, err = run_cli("simulate", "--omega", "4", "--mass-ratio", "0.01", "--amplitude", "0",
                               "--orbits", "3", "--phi0-deg", "0.02", "--atmosphere", "--inclination",
                               "90", "--json")
    assert rc == 0, err
    d = json.loads(out)
    f = fig4_forcing(0.01, model=PAPER_DRAG, normalisation="dynamics")
    k = np.arange(f.a.size)
    den = np.where(k == 2, np.inf, 4.0 - k ** 2)
    tau = np.linspace(0, 6 * math.pi, 3001)
    ph = np.outer(tau, k)
    php = f.scale * (np.cos(ph) @ (f.a / den) + np.sin(ph) @ (f.b / den))
    dphp0 = f.scale * float(k @ (f.b / den))
    phi = php + (0.02 - php[0]) * np.cos(2 * tau) - dphp0 / 2 * np.sin(2 * tau)
    assert d["final_roll_deg"] == pytest.approx(phi[-1], rel=1e-6)
    assert d["max_roll_deg"] == pytest.approx(np.max(np.abs(phi)), rel=1e-4)
    assert d["atmosphere"] is True and d["forcing_first_harmonic_deg"] > 0


def test_never_reaching_one_degree_is_null():
    rc, out, _ = run_cli("simulate", "--omega", "4", "--mass-ratio", "0.01", "--amplitude", "0",
                             "--orbits", "2", "--json")
    d = json.loads(out)
    assert rc == 0 and d["orbits_to_1deg"] is None
    assert d["max_roll_deg"] == pytest.approx(0.02, rel=1e-9)       # phi0 cos 2 tau
    assert d["final_roll_deg"] == pytest.approx(0.02, rel=1e-6)


def test_equatorial_atmosphere_adds_nothing():
    args = BASE + ["--orbits", "3", "--json"]
    _, out0, _ = run_cli(*args)
    _, out1, _ = run_cli(*args + ["--atmosphere", "--inclination", "0"])
    assert json.loads(out1)["final_roll_deg"] == pytest.approx(json.loads(out0)["final_roll_deg"], rel=1e-9)


def test_out_csv_and_png(tmp_path):
    csv = tmp_path / "roll.csv"
    rc, out, err = run_cli(*BASE + ["--orbits", "2", "--atmosphere", "--out", str(csv)])
    assert rc == 0, err
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    header = csv.read_text().splitlines()[0].split(",")
    assert header == ["orbits", "tau_rad", "phi_deg", "phidot_deg_per_rad", "forcing_deg"]
    assert data.shape[0] == 401 and data[-1, 0] == pytest.approx(2.0)
    assert data[0, 2] == pytest.approx(0.02)
    png = tmp_path / "roll.png"
    rc, _, err = run_cli(*BASE + ["--orbits", "2", "--out", str(png)])
    assert rc == 0, err
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("extra, word", [
    (["--omega", "0"], "--omega"),
    (["--omega", "-4"], "--omega"),
    (["--omega", "nan"], "--omega"),
    (["--omega", "four"], "--omega"),
    (["--mass-ratio", "-0.1"], "--mass-ratio"),
    (["--amplitude", "1"], "--amplitude"),
    (["--amplitude", "-0.2"], "--amplitude"),
    (["--orbits", "0"], "--orbits"),
    (["--orbits", "1e6"], "--orbits"),
    (["--orbits", "800"], "--orbits"),                 # 930 e-folding times: the linear roll would overflow
    (["--phi0-deg", "120"], "--phi0-deg"),
    (["--phi0-deg", "inf"], "--phi0-deg"),
    (["--variant", "bogus"], "--variant"),
    (["--atmosphere", "--inclination", "200"], "--inclination"),
    (["--atmosphere", "--inclination", "-1"], "--inclination"),
    (["--atmosphere", "--density-scale", "-2"], "--density-scale"),
    (["--atmosphere", "--tether-diameter-mm", "-1"], "--tether-diameter-mm"),
    (["--atmosphere", "--tether-diameter-mm", "1000"], "--tether-diameter-mm"),
    (["--atmosphere", "--normalisation", "bogus"], "--normalisation"),
    (["--atmosphere", "--u0-deg", "x"], "--u0-deg"),
    (["--inclination", "90"], "--inclination"),
    (["--density-scale", "2"], "--density-scale"),
    (["--out", "roll.txt"], "--out"),
])
def test_bad_input_one_line_exit_2(extra, word):
    argv = list(BASE)
    # replace an existing option's value, or append
    if extra[0] in argv:
        i = argv.index(extra[0])
        argv[i + 1] = extra[1]
        extra = extra[2:]
    rc, out, err = run_cli(*argv + extra)
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert word in lines[0]
    assert any(w in lines[0] for w in ("must", "choose from", "expected", "needs"))  # says what is valid
    assert "Traceback" not in err


@pytest.mark.slow
def test_missing_required_parameter_subprocess():
    rc, out, err = run_process("simulate", "--omega", "4", "--mass-ratio", "0.01")
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "--amplitude" in err
