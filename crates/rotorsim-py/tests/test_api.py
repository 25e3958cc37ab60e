"""The Python API: cases, arrays (dtypes, shapes, units), errors, sweeps and analyses."""

import numpy as np
import pytest

import rotorsim

FIG9 = "fig9-torsion-stiff-rub"


@pytest.fixture(scope="module")
def fig9():
    return rotorsim.run(rotorsim.Case.paper(FIG9))


def test_cases_are_built_validated_and_copied_on_change():
    assert set(rotorsim.paper_cases()) >= {FIG9, "fig5-lateral", "fig8-torsion-stiff"}
    default = rotorsim.Case.default()
    assert default.name == FIG9
    base = rotorsim.Case.paper(FIG9)
    changed = base.with_(**{"stator.clearance_m": 1.5e-5, "name": "tighter"})
    assert changed.name == "tighter" and base.name == FIG9, "with_ returns a copy"
    assert "clearance_m = 1.5e-5" in changed.to_toml() or "clearance_m = 0.000015" in changed.to_toml()
    assert rotorsim.Case.from_toml_text(changed.to_toml()) == changed, "to_toml round-trips"
    with pytest.raises(rotorsim.CaseError, match="one of"):
        rotorsim.Case.paper("fig99")
    with pytest.raises(rotorsim.CaseError, match="cannot read"):
        rotorsim.Case.from_toml("/nonexistent/case.toml")
    assert issubclass(rotorsim.CaseError, ValueError)


def test_case_files_load(tmp_path):
    p = tmp_path / "my.toml"
    p.write_text(rotorsim.Case.paper("fig8-torsion-stiff").to_toml())
    assert rotorsim.Case.from_toml(p) == rotorsim.Case.paper("fig8-torsion-stiff")


def test_arrays_are_float64_on_the_output_grid_in_si_units(fig9):
    r = fig9
    n = r.summary["samples"]
    assert len(r) == n > 1000
    for name, a in r.columns.items():
        assert isinstance(a, np.ndarray) and a.shape == (n,), name
        assert a.dtype == (np.bool_ if name == "in_contact" else np.float64), name
        assert a.flags["C_CONTIGUOUS"]
    assert r.t[0] == 0.0 and np.allclose(np.diff(r.t), 1e-3, rtol=1e-9, atol=0)
    # Units: deflections of tens of micrometres, the speed in rpm on the ramp to 10 000 rpm in 20 s.
    assert 1e-5 < np.max(r.r) < 1e-4
    assert np.max(r.r) <= r.summary["r_max_m"]
    assert np.allclose(np.hypot(r.x, r.y), r.r, rtol=1e-12)
    assert abs(r.speed_rpm[1000] - 500.0) < 10.0, "1 s into a 20 s ramp to 10 000 rpm"
    assert np.max(np.abs(r.psi)) <= r.summary["psi_max_abs_rad"]
    assert r.in_contact.any()


def test_contacts_are_columns_of_one_length(fig9):
    c = fig9.contacts
    n = fig9.summary["contact_count"]
    assert n > 0
    for k in ("start_s", "end_s", "speed_rpm", "max_penetration_m", "max_normal_force_n"):
        assert c[k].dtype == np.float64 and c[k].shape == (n,), k
    assert c["stator"].dtype == np.int64
    assert set(c["whirl"]) <= {"forward", "backward"} and len(c["whirl"]) == n
    assert np.all(c["end_s"] >= c["start_s"])
    assert c["start_s"][0] == fig9.summary["first_contact_time_s"]


def test_to_pandas(fig9):
    pd = pytest.importorskip("pandas")
    df = fig9.to_pandas()
    assert list(df.columns) == list(fig9.columns) and len(df) == len(fig9)
    assert df["x_m"].dtype == np.float64
    contacts = fig9.to_pandas("contacts")
    assert len(contacts) == fig9.summary["contact_count"]
    assert isinstance(contacts, pd.DataFrame)


def test_a_solver_failure_raises_solver_error_with_the_partial_result():
    case = rotorsim.Case.paper(FIG9).with_(**{"solver.max_steps": 200})
    with pytest.raises(rotorsim.SolverError) as err:
        rotorsim.run(case)
    result = err.value.result
    assert result.outcome == "solver-failure"
    assert str(err.value) == result.summary["outcome_description"]
    assert 0 < len(result) < 1000
    assert rotorsim.run(case, check=False).outcome == "solver-failure"


def test_stop_rules_are_outcomes_not_errors(fig9):
    assert fig9.outcome == "dry-whip"


CLEARANCES = [1.3e-5, 1.45e-5, 1.6e-5, 1.7e-5, 1.8e-5, 2.0e-5, 2.3e-5, 2.65e-5]


def comparable(summary):
    flat = rotorsim._flatten(summary)
    flat.pop("wall_time_s")
    return flat


def test_a_sweep_of_8_returns_in_order_and_equals_8_single_runs():
    base = rotorsim.Case.paper(FIG9).with_(**{"solver.end_time_s": 8.0})
    table = rotorsim.sweep(base, {"stator.clearance_m": CLEARANCES}, as_pandas=False)
    assert list(table["stator.clearance_m"]) == CLEARANCES
    singles = [rotorsim.run(base.with_(**{"stator.clearance_m": c}), check=False) for c in CLEARANCES]
    for i, single in enumerate(singles):
        row = {k: v[i] for k, v in table.items() if k not in ("stator.clearance_m", "wall_time_s")}
        expected = comparable(single.summary)
        assert set(row) >= set(expected)
        # Keys only other runs have (another outcome's details) are missing here: NaN.
        assert all(np.isnan(row[k]) for k in set(row) - set(expected))
        for k, v in expected.items():
            got = row[k]
            if v is None:
                assert np.isnan(got), k
            else:
                assert got == v, (i, k)
    assert table["solver.steps"].dtype == np.int64
    assert table["r_max_m"].dtype == np.float64
    # run_many gives the same results as single runs, series included.
    many = rotorsim.run_many([s.case for s in singles], workers=2)
    for a, b in zip(many, singles):
        assert comparable(a.summary) == comparable(b.summary)
        assert np.array_equal(a.x, b.x)


def test_sweep_returns_a_dataframe_when_pandas_is_there():
    pd = pytest.importorskip("pandas")
    base = rotorsim.Case.paper(FIG9).with_(**{"solver.end_time_s": 3.0})
    df = rotorsim.sweep(base, [{"stator.friction_coefficient": 0.1}, {"stator.friction_coefficient": 0.3}])
    assert isinstance(df, pd.DataFrame) and len(df) == 2
    assert list(df["stator.friction_coefficient"]) == [0.1, 0.3]
    assert {"r_max_m", "outcome", "energy.residual_j", "solver.steps"} <= set(df.columns)


def test_sweep_checks_every_variation_first():
    base = rotorsim.Case.paper(FIG9)
    with pytest.raises(rotorsim.CaseError, match="clearnce_m"):
        rotorsim.sweep(base, {"stator.clearnce_m": [1e-5, 2e-5]})
    with pytest.raises(ValueError, match="as many values"):
        rotorsim.sweep(base, {"stator.clearance_m": [1e-5, 2e-5], "stator.friction_coefficient": [0.1]})


def test_steady_returns_arrays_and_a_classification():
    s = rotorsim.steady(rotorsim.Case.paper("fig8-torsion-stiff"), 3000, discard_revs=200, revs=40)
    assert s.response_label == "period-1"
    assert s.poincare["x_m"].dtype == np.float64 and len(s.poincare["x_m"]) >= 39
    f, a = s.spectrum
    assert f.dtype == a.dtype == np.float64 and f.shape == a.shape
    assert abs(f[np.argmax(a)] - 50.0) < 1.0, "the 1X line at 3000 rpm = 50 Hz"
    assert s.orders.shape == (5, 2)
    assert s.summary["outcome"] == "completed"


def test_bifurcation_gives_one_point_per_value_in_order():
    b = rotorsim.bifurcation(rotorsim.Case.paper(FIG9), "speed", [1500, 1663, 1800], discard_revs=30, revs=20)
    assert list(b.values) == [1500, 1663, 1800]
    assert len(b.sections) == 3 and all(s.shape[1] == 2 for s in b.sections)
    d = b.diagram()
    assert len(d["x_m"]) == sum(len(s) for s in b.sections)
    with pytest.raises(ValueError, match="param"):
        rotorsim.bifurcation(rotorsim.Case.paper(FIG9), "mass", [1.0])
