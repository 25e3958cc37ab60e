"""Finite-element rotors: FeCase and modes equal `rotorsim modes`."""

import json

import numpy as np
import pytest

import rotorsim
from conftest import ROOT, run_cli

TWO_DISK = ROOT / "examples" / "rotors" / "two-disk.toml"


def test_modes_equal_the_cli_modes_json(cli, tmp_path):
    run_cli(cli, "modes", str(TWO_DISK), "--speed-rpm", "3000", "-o", str(tmp_path))
    expected = json.loads((tmp_path / "modes.json").read_text())
    got = rotorsim.modes(rotorsim.FeCase.from_toml(TWO_DISK), 3000)
    assert got.data == expected
    f = got.natural_frequency_rad_s
    assert f.dtype == np.float64 and f.shape == (len(expected["modes"]),)
    assert np.all(np.diff(f) >= 0), "sorted by natural frequency"
    assert f[0] == expected["modes"][0]["natural_frequency_rad_s"]
    shape = got.shape(0)
    assert shape["x"].dtype == np.complex128 and len(shape["position_m"]) == expected["nodes"]


def test_fe_case_errors_carry_the_cli_message(cli):
    p = run_cli(cli, "modes", str(TWO_DISK), "--set", "disk[0].mas_kg=3.0", check=False)
    assert p.returncode == 2
    expected = p.stderr.strip().splitlines()[-1][len("error: "):]
    with pytest.raises(rotorsim.CaseError) as err:
        rotorsim.FeCase.from_toml(TWO_DISK).with_(**{"disk[0].mas_kg": 3.0})
    assert str(err.value) == expected
    with pytest.raises(rotorsim.CaseError, match="finite-element"):
        rotorsim.FeCase.from_toml_text(rotorsim.Case.default().to_toml())


RUB = ROOT / "examples" / "rotors" / "jeffcott-fe-rub.toml"


def test_a_finite_element_run_equals_the_cli_run(cli, tmp_path):
    sets = {"solver.end_time_s": 4.0, "stator[0].clearance_m": 1.6e-5}
    args = [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]
    run_cli(cli, "run", str(RUB), *args, "-q", "-o", str(tmp_path))
    expected = json.loads((tmp_path / "summary.json").read_text())
    r = rotorsim.run(rotorsim.FeCase.from_toml(RUB).with_(**sets))
    got = r.summary
    assert list(got) == list(expected), "the same keys in the same order"
    for k in ("r_max_m", "contact_count", "max_penetration_m", "final_speed_rpm", "probes", "reduction"):
        assert got[k] == expected[k], k
    # The first probe's columns, and the contact flag of any stator.
    assert r.x is r.columns["x_node4_m"]
    assert np.max(r.r) <= got["r_max_m"] and np.any(r.in_contact)
    # The deepest penetration is R_max beyond the clearance set.
    assert abs(got["max_penetration_m"] - (got["r_max_m"] - 1.6e-5)) < 1e-17
    with pytest.raises(TypeError, match="rotorsim.Case or rotorsim.FeCase"):
        rotorsim.run("jeffcott-fe-rub.toml")


def test_a_finite_element_steady_run_equals_the_cli_steady_json_at_the_named_probe(cli, tmp_path):
    args = ["--speed-rpm", "3000", "--discard-revs", "300", "--revs", "20", "--probe-node", "8"]
    run_cli(cli, "steady", str(TWO_DISK), *args, "-o", str(tmp_path))
    expected = json.loads((tmp_path / "steady.json").read_text())
    got = rotorsim.steady(rotorsim.FeCase.from_toml(TWO_DISK), 3000, discard_revs=300, revs=20, probe_node=8)
    assert got.data["probe"] == expected["probe"] == "node8"
    assert got.data["orders"] == expected["orders"]
    assert got.data["poincare"] == expected["poincare"]
    # The 1X amplitude at node 8 is the linear unbalance response's there.
    run_cli(cli, "unbalance-response", str(TWO_DISK), "--to-rpm", "3000", "--steps", "2", "-o", str(tmp_path / "ur"))
    rows = [l.split(",") for l in (tmp_path / "ur" / "unbalance_response.csv").read_text().splitlines()[1:]]
    linear = next(float(r[2]) for r in rows if r[1] == "8" and abs(float(r[0]) - 3000) < 1e-9)
    assert abs(got.data["orders"][0][1] - linear) < 1e-5 * linear


def test_a_finite_element_bifurcation_equals_the_cli_at_the_named_probe(cli, tmp_path):
    run_cli(cli, "bifurcation", str(TWO_DISK), "--from", "2000", "--to", "3000", "--steps", "1",
            "--discard-revs", "300", "--revs", "5", "--probe-node", "8", "-o", str(tmp_path))
    rows = [l.split(",") for l in (tmp_path / "bifurcation.csv").read_text().splitlines()[1:]]
    got = rotorsim.bifurcation(rotorsim.FeCase.from_toml(TWO_DISK), "speed", [2000, 3000],
                               discard_revs=300, revs=5, probe_node=8)
    xs = [x for p in got.points for x, _ in p["section"]]
    assert xs == [float(r[1]) for r in rows]
    with pytest.raises(rotorsim.CaseError, match="--continue"):
        rotorsim.bifurcation(rotorsim.FeCase.from_toml(TWO_DISK), "speed", [2000, 3000], continuation=True)


def test_variations_of_a_finite_element_case_are_its_runs():
    base = rotorsim.FeCase.from_toml(RUB).with_(**{"solver.end_time_s": 4.0})
    table = rotorsim.sweep(base, {"stator[0].clearance_m": [1.6e-5, 1.8e-5]}, as_pandas=False)
    for i, c in enumerate([1.6e-5, 1.8e-5]):
        one = rotorsim.run(base.with_(**{"stator[0].clearance_m": c})).summary
        assert table["r_max_m"][i] == one["r_max_m"]
        assert table["max_penetration_m"][i] == pytest.approx(max(0.0, one["r_max_m"] - c), abs=1e-15)
    # A value the start-up's rules refuse is refused before any point runs.
    with pytest.raises(rotorsim.CaseError, match="clearance_m"):
        rotorsim.sweep(base, {"stator[0].clearance_m": [1.6e-5, -1.0]})


def test_load_reads_either_model_by_its_model_key(tmp_path):
    assert isinstance(rotorsim.load(TWO_DISK), rotorsim.FeCase)
    paper = tmp_path / "paper.toml"
    paper.write_text(rotorsim.Case.paper("fig8-torsion-stiff").to_toml())
    case = rotorsim.load(paper)
    assert isinstance(case, rotorsim.Case) and case.name == "fig8-torsion-stiff"
    # Either runs through the same call.
    assert rotorsim.run(rotorsim.load(RUB).with_(**{"solver.end_time_s": 0.5})).outcome == "completed"


def test_modes_of_the_four_dof_rotor_equal_the_cli_modes_json(cli, tmp_path):
    run_cli(cli, "modes", "--paper-case", "fig9-torsion-stiff-rub", "--speed-rpm", "1000", "-o", str(tmp_path))
    expected = json.loads((tmp_path / "modes.json").read_text())
    got = rotorsim.modes(rotorsim.Case.paper("fig9-torsion-stiff-rub"), 1000)
    assert got.data == expected
    assert got.natural_frequency_rad_s[0] == pytest.approx((5e5 / 16.4701) ** 0.5, rel=1e-9)


def test_steady_and_bifurcation_write_the_cli_files(cli, tmp_path):
    fe = rotorsim.FeCase.from_toml(TWO_DISK)
    args = ["--discard-revs", "300", "--revs", "10", "--probe-node", "8"]
    run_cli(cli, "steady", str(TWO_DISK), "--speed-rpm", "3000", *args, "-o", str(tmp_path / "cli-s"))
    rotorsim.steady(fe, 3000, discard_revs=300, revs=10, probe_node=8).write(tmp_path / "py-s")
    for name in ("poincare.csv", "full_spectrum.csv"):
        assert (tmp_path / "py-s" / name).read_text() == (tmp_path / "cli-s" / name).read_text(), name
    run_cli(cli, "bifurcation", str(TWO_DISK), "--from", "2000", "--to", "3000", "--steps", "1", *args, "-o", str(tmp_path / "cli-b"))
    rotorsim.bifurcation(fe, "speed", [2000, 3000], discard_revs=300, revs=10, probe_node=8).write(tmp_path / "py-b")
    assert (tmp_path / "py-b" / "bifurcation.csv").read_text() == (tmp_path / "cli-b" / "bifurcation.csv").read_text()


def test_modes_write_the_cli_files(cli, tmp_path):
    run_cli(cli, "modes", str(TWO_DISK), "--speed-rpm", "3000", "-o", str(tmp_path / "cli"))
    rotorsim.modes(rotorsim.FeCase.from_toml(TWO_DISK), 3000).write(tmp_path / "py")
    assert (tmp_path / "py" / "modes.csv").read_text() == (tmp_path / "cli" / "modes.csv").read_text()
    assert sorted(p.name for p in (tmp_path / "py").iterdir()) == sorted(p.name for p in (tmp_path / "cli").iterdir())


def test_a_bad_start_up_value_is_refused_where_it_is_set(cli):
    # As `rotorsim check` refuses it: the stator's clearance is a start-up section's value.
    p = run_cli(cli, "check", str(RUB), "--set", "stator[0].clearance_m=-1.0", check=False)
    assert p.returncode == 2
    expected = p.stderr.strip().splitlines()[-1][len("error: "):]
    with pytest.raises(rotorsim.CaseError) as e:
        rotorsim.FeCase.from_toml(RUB).with_(**{"stator[0].clearance_m": -1.0})
    assert "clearance_m" in str(e.value) and "clearance_m" in expected
