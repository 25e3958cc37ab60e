"""The cost of a Dask cluster per sweep point: the same points of a sweep file through
`rotorsim.sweep` locally (the library's threads), on a ProcessPoolExecutor and on a Dask
LocalCluster, each with two workers, timed alternately in one run; medians of repeats.

Two sweeps: every 5th point of examples/sweeps/bench-1000.toml (fig9 to 5 s, about 15 ms of CPU
a point), and the same points cut to 10 ms of simulated time (almost no work: the overhead
alone). The per-point overhead is (median wall on the executor - median wall locally) / points.
The cluster's start-up (LocalCluster with two worker processes) is timed separately.

Needs the rotorsim wheel and dask[distributed] (the venv crates/rotorsim-py/ci.sh makes):
    crates/rotorsim-py/.venv-ci/bin/python bench/sweep_dask_overhead.py [--repeats 5]
"""
import argparse
import json
import statistics
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import distributed

import rotorsim

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "examples" / "sweeps" / "bench-1000.toml"


def timed(f):
    start = time.perf_counter()
    table = f()
    return time.perf_counter() - start, table


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--every", type=int, default=5, help="take every N-th run id of bench-1000")
    args = ap.parse_args()
    text = BENCH.read_text()
    sweeps = {
        "fig9 to 5 s": rotorsim.Sweep.from_toml_text(text, BENCH),
        "fig9 to 10 ms": rotorsim.Sweep.from_toml_text(text.replace("= 5.0 }", "= 0.01 }"), BENCH),
    }
    started = time.perf_counter()
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = distributed.Client(cluster)
    startup = time.perf_counter() - started
    dask = client.get_executor()
    pool = ProcessPoolExecutor(2)
    report = {"cluster_startup_s": startup, "repeats": args.repeats, "sweeps": {}}
    for name, sweep in sweeps.items():
        ids = list(range(0, len(sweep), args.every))
        runs = {
            "local (2 threads)": lambda: rotorsim._sweep.run_sweep(sweep, workers=2, run_ids=ids, as_pandas=False),
            "ProcessPoolExecutor(2)": lambda: rotorsim._sweep.run_sweep(sweep, pool, run_ids=ids, as_pandas=False),
            "Dask LocalCluster(2 processes)": lambda: rotorsim._sweep.run_sweep(sweep, dask, run_ids=ids, as_pandas=False),
        }
        for f in runs.values():  # warm-up: imports, worker start-up, page cache
            f()
        walls = {k: [] for k in runs}
        tables = {}
        for _ in range(args.repeats):
            for k, f in runs.items():
                w, tables[k] = timed(f)
                walls[k].append(w)
        local = statistics.median(walls["local (2 threads)"])
        outcomes = tables["local (2 threads)"]["outcome"]
        for k, t in tables.items():
            assert list(t["r_max_m"]) == list(tables["local (2 threads)"]["r_max_m"]), k
        report["sweeps"][name] = {
            "points": len(ids),
            "outcomes": {o: outcomes.count(o) for o in sorted(set(outcomes))},
            "run_wall_time_s_median": float(statistics.median(tables["local (2 threads)"]["wall_time_s"])),
            "executors": {
                k: {"walls_s": w, "median_s": statistics.median(w),
                    "overhead_per_point_ms": 1e3 * (statistics.median(w) - local) / len(ids)}
                for k, w in walls.items()
            },
        }
        print(json.dumps({name: report["sweeps"][name]}, indent=2), flush=True)
    client.close()
    cluster.close()
    pool.shutdown()
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
