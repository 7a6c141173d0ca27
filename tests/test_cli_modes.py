"""The CLI contract of `stsbook modes` (run in this process by `cli_runner.run_cli`).

Expected numbers are closed forms: the rigid librations sqrt(3) and 2, the massless-subsatellite
Legendre frequencies Omega^2 = 3k(2k - 1), Omega_out^2 = Omega_in^2 + 1, and scipy's Mathieu
characteristic value for the tongue edge.
"""
import json
import math

import pytest
from cli_runner import run_cli
from scipy.special import mathieu_b


def run(*args):
    return run_cli("modes", *args)


def test_json_contract_massless_limit():
    rc, out, err = run("--mass-ratio", "0", "--count", "4", "--json")
    assert rc == 0, err
    d = json.loads(out)
    assert set(d) >= {"in_plane", "out_of_plane"}
    assert len(d["in_plane"]) == 4 and len(d["out_of_plane"]) == 4
    for k in range(1, 5):
        lam = 3 * k * (2 * k - 1)
        assert d["in_plane"][k - 1] == pytest.approx(math.sqrt(lam), rel=1e-11)
        assert d["out_of_plane"][k - 1] == pytest.approx(math.sqrt(lam + 1), rel=1e-11)


def test_json_paper_mass_ratio():
    rc, out, err = run("--mass-ratio", "2", "--count", "3", "--json")
    assert rc == 0, err
    d = json.loads(out)
    assert d["in_plane"][0] == pytest.approx(math.sqrt(3), rel=1e-12)
    assert d["out_of_plane"][0] == pytest.approx(2.0, rel=1e-12)
    for w_in, w_out in zip(d["in_plane"], d["out_of_plane"]):
        assert w_out ** 2 - w_in ** 2 == pytest.approx(1.0, abs=1e-9)
    # above the fixed-fixed string with the least tension 3 ms l omega_c^2 (interlacing), and near the
    # heavy-subsatellite asymptote 3 mu pi^2 + pi^2 + 21/4 (error O(1/mu))
    assert d["in_plane"][1] > math.pi * math.sqrt(6)
    assert d["in_plane"][1] ** 2 == pytest.approx(7 * math.pi ** 2 + 21 / 4, abs=0.5)
    assert d["in_plane"] == sorted(d["in_plane"])


def test_json_with_amplitude_reports_tongue_membership():
    rc, out, err = run("--mass-ratio", "0", "--count", "3", "--amplitude", "0.2", "--json")
    assert rc == 0, err
    d = json.loads(out)
    t = d["tongues"]["in_plane"][0]
    assert t["mode"] == 2 and t["order"] == 1
    # Omega_2 = sqrt(18); inside tongue 1 iff b_1(q) < 16/18 with q = 2 B0 / Omega, B0 = 6 A / pi
    q = 2 * (6 * 0.2 / math.pi) / math.sqrt(18)
    assert bool(mathieu_b(1, q) < 16 / 18) is True
    assert t["inside"] is True
    assert t["omega_low"] < t["omega"] < t["omega_high"]
    assert d["tongues"]["in_plane"][1]["inside"] is False
    rc, out, _ = run("--mass-ratio", "0", "--count", "2", "--amplitude", "0.01", "--json")
    assert json.loads(out)["tongues"]["in_plane"][0]["inside"] is False


def test_human_readable():
    rc, out, _ = run("--mass-ratio", "0.01", "--count", "3", "--amplitude", "0.01")
    assert rc == 0
    assert "rigid" in out and "1.7320508076" in out and "2.0000000000" in out
    assert "outside" in out and "INSIDE" not in out


@pytest.mark.parametrize("args, word", [
    (("--mass-ratio", "-1"), "--mass-ratio"),
    (("--mass-ratio", "2e6"), "--mass-ratio"),
    (("--mass-ratio", "nan"), "mass-ratio"),
    (("--mass-ratio", "1", "--count", "0"), "count"),
    (("--mass-ratio", "1", "--count", "51"), "count"),
    (("--mass-ratio", "1", "--count", "two"), "count"),
    (("--mass-ratio", "1", "--amplitude", "1.5"), "amplitude"),
    (("--count", "3"), "mass-ratio"),
])
def test_bad_input_is_one_line_exit_2(args, word):
    rc, out, err = run(*args)
    assert rc == 2
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and word in lines[0] and "Traceback" not in err
