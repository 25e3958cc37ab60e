"""A Python run is the CLI's run: the same summary to the last digit, the same time series and
contacts, and the same error messages."""

import csv
import math

import numpy as np
import pytest

import rotorsim
from conftest import cli_summary, run_cli, without_wall_clock


@pytest.mark.parametrize("name", ["fig9-torsion-stiff-rub", "fig5-lateral", "fig11-cross-coupled-rub"])
def test_summary_equals_the_cli_summary_to_the_last_digit(cli, tmp_path, name):
    expected = cli_summary(cli, tmp_path, "--paper-case", name)
    got = rotorsim.run(rotorsim.Case.paper(name)).summary
    assert list(got) == list(expected), "the same keys in the same order"
    assert without_wall_clock(got) == without_wall_clock(expected)
    assert got["wall_time_s"] > 0


def test_overrides_give_the_summary_of_the_same_set_flags(cli, tmp_path):
    sets = {"stator.clearance_m": 1.5e-5, "solver.method": "dopri5", "drive.target_speed_rpm": 4000}
    args = [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]
    expected = cli_summary(cli, tmp_path, "--paper-case", "fig9-torsion-stiff-rub", *args)
    case = rotorsim.Case.paper("fig9-torsion-stiff-rub").with_(**sets)
    assert without_wall_clock(rotorsim.run(case).summary) == without_wall_clock(expected)
    assert case.to_toml() == (tmp_path / "case.toml").read_text()


def test_time_series_and_contacts_equal_the_cli_files(cli, tmp_path):
    cli_summary(cli, tmp_path, "--paper-case", "fig9-torsion-stiff-rub")
    r = rotorsim.run(rotorsim.Case.paper("fig9-torsion-stiff-rub"))
    with open(tmp_path / "timeseries.csv") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert header == list(r.columns)
    assert len(body) == len(r)
    for j, name in enumerate(header):
        column = np.asarray([float(row[j]) for row in body])
        assert np.array_equal(column, r[name].astype(np.float64)), name
    with open(tmp_path / "contacts.csv") as f:
        contacts = list(csv.DictReader(f))
    assert len(contacts) == len(r.contacts["start_s"]) == r.summary["contact_count"]
    for i, c in enumerate(contacts):
        assert float(c["start_s"]) == r.contacts["start_s"][i]
        assert float(c["end_s"]) == r.contacts["end_s"][i]
        # speeds and forces are written with {:e}, not round-trip: compare to the printed digits.
        assert math.isclose(float(c["max_normal_force_n"]), r.contacts["max_normal_force_n"][i], rel_tol=1e-12)
        assert c["whirl"] == r.contacts["whirl"][i]


def cli_error(cli, *args):
    p = run_cli(cli, *args, check=False)
    assert p.returncode == 2, p.stderr
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith("error: ")
    return line[len("error: "):]


def test_a_misspelt_field_raises_case_error_with_the_cli_message(cli):
    expected = cli_error(cli, "run", "--paper-case", "fig9-torsion-stiff-rub", "--set", "stator.clearnce_m=1e-05", "-o", "/nonexistent/never")
    with pytest.raises(rotorsim.CaseError) as err:
        rotorsim.Case.paper("fig9-torsion-stiff-rub").with_(**{"stator.clearnce_m": 1e-5})
    assert str(err.value) == expected
    assert "unknown field `clearnce_m`" in str(err.value)
    assert "clearance_m" in str(err.value), "the message lists the allowed names"


def test_a_bad_case_file_raises_case_error_with_the_cli_message(cli, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('name = "bad"\n[rotor]\ndisk_mas_kg = 16.0\n')
    expected = cli_error(cli, "check", str(path))
    with pytest.raises(rotorsim.CaseError) as err:
        rotorsim.Case.from_toml(path)
    assert str(err.value) == expected
    assert "disk_mas_kg" in str(err.value)


def test_a_value_out_of_range_raises_case_error_with_the_cli_message(cli):
    expected = cli_error(cli, "run", "--paper-case", "fig9-torsion-stiff-rub", "--set", "stator.clearance_m=-1.0", "-o", "/nonexistent/never")
    with pytest.raises(rotorsim.CaseError) as err:
        rotorsim.Case.paper("fig9-torsion-stiff-rub").with_(**{"stator.clearance_m": -1.0})
    assert str(err.value) == expected
    assert "stator.clearance_m" in str(err.value)


def test_steady_equals_the_cli_steady_json(cli, tmp_path):
    import json

    run_cli(cli, "steady", "--paper-case", "fig9-torsion-stiff-rub", "--speed-rpm", "1663", "--discard-revs", "20", "--revs", "30", "-o", str(tmp_path))
    expected = json.loads((tmp_path / "steady.json").read_text())
    got = rotorsim.steady(rotorsim.Case.paper("fig9-torsion-stiff-rub"), 1663, discard_revs=20, revs=30)
    for d in (expected, got.data):
        d["summary"] = without_wall_clock(d["summary"])
    assert got.data == expected


def _cli_builtin_cases(cli):
    """`rotorsim cases` as name -> description (the name padded to a column, then the text)."""
    out = {}
    for line in run_cli(cli, "cases").stdout.splitlines():
        name, _, what = line.partition(" ")
        out[name] = what.strip()
    return out


def test_paper_cases_are_the_cli_built_in_cases(cli):
    expected = _cli_builtin_cases(cli)
    assert any(n.endswith("-scaled") for n in expected) and "fig4-drive" in expected
    got = rotorsim.paper_cases()
    assert list(got) == list(expected), "the same names in the same order"
    assert got == expected, "the same descriptions"


def test_every_cli_built_in_case_resolves_to_the_case_the_cli_runs(cli, tmp_path):
    short = {"solver.end_time_s": 0.002}
    for name in _cli_builtin_cases(cli):
        out = tmp_path / name
        run_cli(cli, "run", "--quiet", "-o", str(out), "--paper-case", name, "--set", "solver.end_time_s=0.002")
        case = rotorsim.Case.paper(name)
        assert case.name == name
        # case.toml holds the CLI's resolved case: for a -scaled one, the clearance from its
        # no-rub run's R_max.
        assert case.with_(**short).to_toml() == (out / "case.toml").read_text(), name
    with pytest.raises(rotorsim.CaseError, match="fig6-lateral-rub-scaled"):
        rotorsim.Case.paper("no-such-case")
