"""Sweep files from Python: the table of `rotorsim.sweep(Sweep, executor)` on a Dask cluster of two
worker processes and on a process pool equals the local sweep and the CLI's sweep.csv row for
row (wall-clock columns aside), failed points included."""

import csv
import math
import os
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

import rotorsim
from conftest import WALL_CLOCK_FIELDS, run_cli

# A base case file whose written `drive.torque_nm` the ramp drive ignores: every valid point has
# one warning, which the points carry only if they keep the keys the base file wrote.
BASE = """name = "fig9-warned"
[drive]
torque_nm = 5.0
"""

# 3 grid values x 2 Monte Carlo samples = 6 runs. Runs 2 and 3 (max_steps = 200) end as solver
# failures, runs 4 and 5 are invalid cases: their output step (10 ms) and end time (5 ms) are each
# valid alone, so the sweep passes its check before running, but not together.
SWEEP = """[sweep]
samples = 2
seed = 3
[base]
case = "base.toml"
set = { "solver.end_time_s" = 4.0 }
[[parameter]]
key = "stator.clearance_m"
values = [1.5e-5, 1.7e-5, 1.6e-5]
group = "g"
[[parameter]]
key = "solver.end_time_s"
values = [4.0, 4.0, 5.0e-3]
group = "g"
[[parameter]]
key = "solver.output_step_s"
values = [1.0e-3, 1.0e-3, 1.0e-2]
group = "g"
[[parameter]]
key = "solver.max_steps"
values = [100000000, 200, 100000000]
group = "g"
[[parameter]]
key = "stator.friction_coefficient"
distribution = "uniform"
low = 0.1
high = 0.3
"""


@pytest.fixture()
def sweep_path(tmp_path):
    (tmp_path / "base.toml").write_text(BASE)
    path = tmp_path / "study.toml"
    path.write_text(SWEEP)
    return path


def cli_rows(cli, path, out):
    """The CLI's sweep.csv of `path`, each cell typed by the sweep's columns (None when empty)."""
    run_cli(cli, "sweep", str(path), "-o", str(out), "-q")
    columns = rotorsim.Sweep.from_toml(path).columns
    with open(out / "sweep.csv", newline="") as f:
        records = list(csv.reader(f))
    assert records[0] == [name for name, _ in columns]
    parse = {"int": int, "float": float, "text": str, "bool": lambda s: s == "true"}
    return [[None if (cell == "" and kind != "text") else parse[kind](cell) for cell, (_, kind) in zip(r, columns)]
            for r in records[1:]]


def rows_of(table, columns):
    """A table (dict of columns) back to rows of plain cells: NaN as None, integral floats of an
    int column (one with empty cells) as int."""
    rows = []
    for i in range(len(table["run_id"])):
        row = []
        for name, kind in columns:
            v = table[name][i]
            v = v.item() if hasattr(v, "item") else v
            if isinstance(v, float) and math.isnan(v):
                v = None
            if kind == "int" and v is not None:
                assert v == int(v), (name, v)
                v = int(v)
            row.append(v)
        rows.append(row)
    return rows


def without_wall_clock(rows, columns):
    drop = {i for i, (name, _) in enumerate(columns) if name in WALL_CLOCK_FIELDS}
    return [[c for j, c in enumerate(r) if j not in drop] for r in rows]


def assert_same_table(a, b, columns):
    assert without_wall_clock(a, columns) == without_wall_clock(b, columns)


def check_outcomes(rows, columns):
    name = [n for n, _ in columns]
    col = {n: [r[name.index(n)] for r in rows] for n in name}
    assert col["run_id"] == list(range(6)), "run_id order"
    assert col["outcome"][2:4] == ["solver-failure"] * 2
    assert col["outcome"][4:6] == ["invalid-case"] * 2
    assert all(o in ("completed", "runaway", "dry-whip") for o in col["outcome"][:2])
    assert "solver.output_step_s" in col["message"][4] and "run 4" in col["message"][4]
    assert col["r_max_m"][4] is None and col["r_max_m"][0] > 0
    assert col["warnings"][:4] == [1, 1, 1, 1], "the base file's ignored drive.torque_nm"
    draws = col["stator.friction_coefficient"]
    assert len(set(draws)) == 6 and all(0.1 <= d <= 0.3 for d in draws)


def test_a_sweep_file_on_a_dask_cluster_equals_the_local_sweep_and_the_cli(cli, sweep_path, tmp_path):
    if os.environ.get("ROTORSIM_REQUIRE_DASK"):
        import distributed
    else:
        distributed = pytest.importorskip("distributed")
    expected = cli_rows(cli, sweep_path, tmp_path / "cli")
    sweep = rotorsim.Sweep.from_toml(sweep_path)
    columns = sweep.columns
    assert len(sweep) == 6
    assert sweep.wall_clock_columns == list(WALL_CLOCK_FIELDS)
    # The points carry their base case: the workers need neither the sweep file nor base.toml.
    (tmp_path / "base.toml").unlink()
    local = rotorsim.sweep(sweep, as_pandas=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        on_dask = rotorsim.sweep(sweep, client.get_executor(), as_pandas=False)
        ran_on = client.run(os.getpid)
    assert len(set(ran_on.values()) - {os.getpid()}) == 2, "two worker processes besides this one"
    for table in (local, on_dask):
        assert list(table) == [name for name, _ in columns]
    assert_same_table(rows_of(on_dask, columns), rows_of(local, columns), columns)
    assert_same_table(rows_of(on_dask, columns), expected, columns)
    check_outcomes(expected, columns)
    assert on_dask["wall_time_s"].dtype == np.float64 and np.all(on_dask["wall_time_s"][:4] > 0)


def test_a_process_pool_and_a_thread_pool_give_the_cli_table(cli, sweep_path, tmp_path):
    expected = cli_rows(cli, sweep_path, tmp_path / "cli")
    columns = rotorsim.Sweep.from_toml(sweep_path).columns
    with ProcessPoolExecutor(2) as pool:
        in_processes = rotorsim.sweep_file(sweep_path, pool, as_pandas=False)
    with ThreadPoolExecutor(2) as pool:
        in_threads = rotorsim.sweep_file(sweep_path, executor=pool, as_pandas=False)
    assert_same_table(rows_of(in_processes, columns), expected, columns)
    assert_same_table(rows_of(in_threads, columns), expected, columns)
    check_outcomes(expected, columns)
    assert in_processes["solver_steps"].dtype == np.float64, "an int column with empty cells: NaN"
    assert in_processes["stator.clearance_m"].dtype == np.float64


def test_a_point_is_plain_toml_and_runs_into_its_row(sweep_path):
    sweep = rotorsim.Sweep.from_toml(sweep_path)
    point = sweep.point(3)
    assert isinstance(point, str) and "run_id = 3" in point and "[base" in point
    row = rotorsim.run_point(point)
    values = sweep.values(3)
    assert row[0] == 3 and row[1:1 + len(values)] == values
    assert row[[n for n, _ in sweep.columns].index("outcome")] == "solver-failure"


def test_bad_sweeps_points_and_executors_are_refused_with_the_reason(cli, sweep_path, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(SWEEP.replace("low = 0.1", "low = 0.4"))
    p = run_cli(cli, "sweep", str(bad), "-o", str(tmp_path / "bad-out"), check=False)
    assert p.returncode == 2
    with pytest.raises(rotorsim.CaseError) as err:
        rotorsim.sweep_file(bad)
    assert str(err.value) == p.stderr.strip().splitlines()[-1][len("error: "):]
    assert "high" in str(err.value)
    sweep = rotorsim.Sweep.from_toml(sweep_path)
    with pytest.raises(IndexError, match="runs 0 to 5"):
        sweep.point(6)
    with pytest.raises(ValueError, match="sweep point"):
        rotorsim.run_point("run_id = 1\n")
    with pytest.raises(TypeError, match="Executor"):
        rotorsim.sweep_file(sweep_path, executor="dask")
    with pytest.raises(TypeError, match="sweep file"):
        rotorsim.sweep(rotorsim.Case.default(), {"stator.clearance_m": [1e-5]}, executor=ThreadPoolExecutor(1))
