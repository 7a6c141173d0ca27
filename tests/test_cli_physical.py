"""`stsbook roll` and `simulate` in physical units: converted through stsbook.physical.STSConfig
(checked here against the circular-orbit rate computed independently), impossible configurations
refused with one line naming the flag, JSON echoing both the physical and the dimensionless values."""
import json
import math

import pytest
from cli_runner import run_cli as run

GM, RE = 3.986004418e14, 6378137.0          # WGS 84 / IERS, as published
SKYHOOK = ["--orbit-altitude-km", "220", "--tether-length-km", "100", "--subsatellite-mass-kg", "170",
           "--tether-mass-kg", "85", "--wave-amplitude-m", "1000"]


@pytest.mark.parametrize("command", ["roll", "simulate"])
def test_physical_units_give_the_dimensionless_point(command):
    period = 2650.0
    rc, out, err = run(command, *SKYHOOK, "--wave-period-s", str(period), "--json")
    assert rc == 0, err
    d = json.loads(out)
    wc = math.sqrt(GM / (RE + 220e3) ** 3)
    assert d["omega"] == pytest.approx(2 * math.pi / period / wc, rel=1e-12)
    assert d["mass_ratio"] == pytest.approx(2.0) and d["amplitude_ratio"] == pytest.approx(0.01)
    ph = d["physical"]
    assert ph["altitude_m"] == 220e3 and ph["tether_length_m"] == 100e3 and ph["wave_period_s"] == period
    assert ph["orbital_period_s"] == pytest.approx(2 * math.pi / wc, rel=1e-12)
    # the same numbers as the dimensionless call
    rc2, out2, _ = run(command, "--omega", repr(d["omega"]), "--mass-ratio", "2", "--amplitude", "0.01", "--json")
    d2 = json.loads(out2)
    same = "trace" if command == "roll" else "max_roll_deg"
    assert d2[same] == pytest.approx(d[same], rel=1e-12) and "physical" not in d2


@pytest.mark.parametrize("args,pattern", [
    (["--orbit-altitude-km", "50", "--tether-length-km", "100", "--subsatellite-mass-kg", "170",
      "--tether-mass-kg", "85", "--wave-amplitude-m", "1000", "--wave-period-s", "2650"],
     "--tether-length-km .*must be less than --orbit-altitude-km.*underground"),
    (SKYHOOK, "--wave-period-s is required"),
    (SKYHOOK + ["--wave-period-s", "2650", "--omega", "2"], "--omega cannot be combined"),
    (SKYHOOK + ["--wave-period-s", "1"], r"Omega from --wave-period-s.*\[0.01, 1000\]"),
    (SKYHOOK[:-2] + ["--wave-amplitude-m", "2e5", "--wave-period-s", "2650"], r"\[0, 1\)"),
    (SKYHOOK[:6] + ["--tether-mass-kg", "0", "--wave-amplitude-m", "1000", "--wave-period-s", "2650"],
     "--tether-mass-kg .*> 0"),
    (["--mass-ratio", "2", "--amplitude", "0.01"], "required: --omega"),
])
def test_impossible_or_incomplete_configurations_one_line_exit_2(args, pattern):
    import re

    rc, out, err = run("roll", *args)
    assert rc == 2 and out == "" and "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and re.search(pattern, lines[0]), err
