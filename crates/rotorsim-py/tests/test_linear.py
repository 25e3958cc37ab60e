"""campbell and unbalance_response from Python: the CLI's JSON to the last digit, the CLI's
files from write(dir), either model, the CLI's checks."""

import json
import math

import pytest

import rotorsim
from conftest import ROOT, run_cli

TWO_DISK = ROOT / "examples" / "rotors" / "two-disk.toml"


def test_campbell_equals_the_cli_campbell_json_and_writes_its_files(cli, tmp_path):
    run_cli(cli, "campbell", str(TWO_DISK), "--to-rpm", "6000", "--steps", "20", "-o", str(tmp_path / "cli"))
    expected = json.loads((tmp_path / "cli" / "campbell.json").read_text())
    got = rotorsim.campbell(rotorsim.FeCase.from_toml(TWO_DISK), 6000, steps=20)
    strip = lambda d: {k: v for k, v in d.items() if k != "wall_time_s"}
    assert strip(got.data) == strip(expected)
    assert got.speeds_rpm[-1] == pytest.approx(6000, rel=1e-12)
    got.write(tmp_path / "py")
    for name in ("campbell.json", "campbell.csv", "campbell.png", "stability.png"):
        assert (tmp_path / "py" / name).exists(), name
    assert (tmp_path / "py" / "campbell.csv").read_text() == (tmp_path / "cli" / "campbell.csv").read_text()


def test_campbell_of_the_paper_rotor_meets_1x_at_its_damped_lateral_frequency():
    got = rotorsim.campbell(rotorsim.Case.paper("fig9-torsion-stiff-rub"), 5000)
    c = next(c for c in got.critical_speeds if c["harmonic"] == 1 and c["kind"] == "lateral" and c["whirl"] == "forward")
    w_n, zeta = math.sqrt(5e5 / 16.4701), 0.0175
    assert c["speed_rad_s"] == pytest.approx(w_n * math.sqrt(1 - zeta**2), rel=1e-5)


def test_unbalance_response_equals_the_cli_json_and_checks_like_it(cli, tmp_path):
    run_cli(cli, "unbalance-response", str(TWO_DISK), "--to-rpm", "4000", "--steps", "40",
            "--operating-rpm", "2500..3500", "-o", str(tmp_path / "cli"))
    expected = json.loads((tmp_path / "cli" / "unbalance_response.json").read_text())
    got = rotorsim.unbalance_response(rotorsim.FeCase.from_toml(TWO_DISK), 4000, steps=40, operating_rpm=(2500, 3500))
    assert got.data == expected
    assert got.probe(8)["major_m"].shape == (40,)
    got.write(tmp_path / "py")
    assert (tmp_path / "py" / "unbalance_response.csv").read_text() == (tmp_path / "cli" / "unbalance_response.csv").read_text()
    with pytest.raises(ValueError, match=r"to_rpm = -1: must be a finite speed > 0"):
        rotorsim.unbalance_response(rotorsim.FeCase.from_toml(TWO_DISK), -1)
    with pytest.raises(ValueError, match=r"nodes = 99: node 99 does not exist"):
        rotorsim.unbalance_response(rotorsim.FeCase.from_toml(TWO_DISK), 3000, nodes=[99])
    with pytest.raises(ValueError, match=r"modes = 9: must be 1 to 4"):
        rotorsim.campbell(rotorsim.Case.default(), 3000, modes=9)


def test_critical_speeds_and_static_equal_the_cli_files(cli, tmp_path):
    fe = rotorsim.FeCase.from_toml(TWO_DISK)
    run_cli(cli, "critical-speeds", str(TWO_DISK), "-o", str(tmp_path / "cs"))
    got = rotorsim.critical_speeds(fe)
    assert got.data == json.loads((tmp_path / "cs" / "critical_speeds.json").read_text())
    assert len(got.data["map"]["at_bearing_stiffness"]) == 4
    got.write(tmp_path / "py-cs")
    assert (tmp_path / "py-cs" / "critical_speeds.csv").read_text() == (tmp_path / "cs" / "critical_speeds.csv").read_text()
    run_cli(cli, "static", str(TWO_DISK), "-o", str(tmp_path / "st"))
    s = rotorsim.static_deflection(fe)
    assert s.data == json.loads((tmp_path / "st" / "static.json").read_text())
    # The bearings carry the weight.
    reactions = sum(r["fy_n"] for r in s.data["static"]["reactions"])
    assert reactions == pytest.approx(s.data["static"]["weight_n"], rel=1e-9)
    with pytest.raises(ValueError, match="needs a finite-element rotor"):
        rotorsim.critical_speeds(rotorsim.Case.default())


def test_a_speed_range_from_above_zero_finds_the_same_critical_speeds_and_peaks():
    fe = rotorsim.FeCase.from_toml(TWO_DISK)
    full, part = rotorsim.campbell(fe, 6000, steps=60), rotorsim.campbell(fe, 6000, steps=50, from_rpm=1000)
    assert part.speeds_rpm[0] == pytest.approx(1000, rel=1e-12) and len(part.speeds_rpm) == 51
    assert part.data["from_rpm"] == 1000
    # Critical speeds are located on the exact spectrum (to 1e-10), not on the grid: those
    # above 1000 rpm are the same on either grid.
    above = lambda c: sorted((x["harmonic"], x["whirl"], round(x["speed_rpm"], 4)) for x in c.critical_speeds if x["speed_rpm"] > 1050)
    assert above(part) == above(full) and above(full)
    u_full, u_part = rotorsim.unbalance_response(fe, 4000, steps=400), rotorsim.unbalance_response(fe, 4000, steps=100, from_rpm=2000)
    assert u_part.speeds_rpm[0] == pytest.approx(2000, rel=1e-12) and len(u_part.speeds_rpm) == 101
    peak = lambda u: [p["speed_rpm"] for p in u.probe(4)["peaks"] if p["speed_rpm"] > 2100]
    assert peak(u_part) == pytest.approx(peak(u_full), rel=1e-9) and peak(u_full)
    with pytest.raises(ValueError, match=r"from_rpm = 7000: must be a finite speed >= 0 below to_rpm = 6000"):
        rotorsim.campbell(fe, 6000, from_rpm=7000)


def test_a_waterfall_equals_the_cli_waterfall_csv(cli, tmp_path):
    sets = {"solver.end_time_s": 3.0, "drive.profile": "ramp", "drive.target_speed_rpm": 3000.0, "drive.ramp_time_s": 3.0}
    args = [a for k, v in sets.items() for a in ("--set", f"{k}={json.dumps(v)}")]
    run_cli(cli, "waterfall", str(TWO_DISK), "--probe-node", "8", *args, "-o", str(tmp_path / "cli"))
    w = rotorsim.waterfall(rotorsim.FeCase.from_toml(TWO_DISK).with_(**sets), probe_node=8)
    assert w.data["probe"] == "node8"
    assert w.amplitude_m.shape == (len(w.time_s), len(w.frequency_hz))
    w.write(tmp_path / "py")
    assert (tmp_path / "py" / "waterfall.csv").read_text() == (tmp_path / "cli" / "waterfall.csv").read_text()
    # Each late window's strongest line is the forward 1X.
    k = w.amplitude_m[-1].argmax()
    assert abs(w.frequency_hz[k] - w.speed_rpm[-1] / 60) <= 2 / w.data["window_s"]


def test_static_deflection_of_the_paper_rotor_is_its_weight_over_the_shaft_stiffness():
    s = rotorsim.static_deflection(rotorsim.Case.paper("fig9-torsion-stiff-rub"))
    assert s.data["static"]["y_m"][0] == pytest.approx(-16.4701 * 9.80665 / 5e5, rel=1e-9)


def test_bearing_gives_the_film_equilibrium_and_coefficients_of_the_cli(cli, tmp_path):
    example = ROOT / "examples" / "rotors" / "fluid-film.toml"
    fe = rotorsim.FeCase.from_toml(str(example))
    b = rotorsim.bearing(fe, 0, [1500.0, 3000.0])
    points = b.data["points"]
    assert [p["speed_rpm"] for p in points] == pytest.approx([1500.0, 3000.0], rel=1e-12)
    # The eccentricity falls with speed; the minimum film is c (1 - e).
    assert points[1]["eccentricity_ratio"] < points[0]["eccentricity_ratio"] < 1.0
    for p in points:
        assert p["min_film_m"] == pytest.approx(5e-5 * (1.0 - p["eccentricity_ratio"]), rel=1e-12)
    b.write(tmp_path / "py")
    run_cli(cli, "bearing", str(example), "--node", "0", "--speed-rpm", "1500,3000", "-o", str(tmp_path / "cli"))
    a = json.loads((tmp_path / "py" / "bearing.json").read_text())
    c = json.loads((tmp_path / "cli" / "bearing.json").read_text())
    assert a["points"] == c["points"]
    with pytest.raises(ValueError, match="node = 4"):
        rotorsim.bearing(fe, 4, [3000.0])
    with pytest.raises(ValueError, match="speed_rpm = 0"):
        rotorsim.bearing(fe, 0, [0.0])
