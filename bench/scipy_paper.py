"""rotorsim against scipy's solve_ivp on the paper's fig8 start-up and the fig9 rub case.

The scipy side integrates the independent Python model of validation/paper_model.py at the
same tolerances as rotorsim (rtol 1e-9 and the same per-component atol), output every 1 ms
(t_eval, kept in memory, nothing written), and, for fig9, with the contact switched at
terminal events. Without a step limit solve_ivp only sees a contact whose excursion straddles
a step end; max_step is set to what it needs to find every contact rotorsim finds.

Solver time on both sides, no output writing: scipy's solve_ivp calls (timed in Python), and
rotorsim's `case_run` bench binary (`crates/rotorsim/benches/case_run.rs`, whatever the source
tree builds), run twice per scipy repeat, interleaved with them: with the 1 ms rows formed
and discarded (as a run writing a file forms them) and with BENCH_ROWS=0 (a sweep's sink, no
rows). Each case_run call reports the median wall time of its BENCH_REPEATS runs; the table
gives the median of those medians, and beside it CPU times (scipy's thread time per solve;
case_run's process CPU time over its repeats, which includes reading the case once), the
steadier measure on a loaded machine. The agreement (largest |R difference| on the grid over R_max) is
between scipy and `rotorsim run` with the same case (whose CSV is read once; its wall time,
CSV writing included, is printed for reference).

Usage (from the repository root, after cargo build --release and bench/setup_venv.sh):
    bench/.venv/bin/python bench/scipy_paper.py [repeats]
"""
import json
import os
import re
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "validation"))
import paper_model as pm  # noqa: E402

RTOL = 1e-9
W_L = np.sqrt(pm.K_LAT / (pm.M_DISK + pm.M_U))
J_DP = pm.J_D + pm.M_U * pm.E @ pm.E
W_T = np.sqrt(pm.K_T * (pm.J_M + J_DP) / (pm.J_M * J_DP))
# rotorsim's absolute tolerances: rtol times 1 rad, 1e-6 rad, 1e-6 m, and their rates.
ATOL = RTOL * np.array([1.0, 1e-6, 1e-6, 1e-6, 1.0, 1e-6 * max(W_T, W_L), 1e-6 * W_L, 1e-6 * W_L])
STATOR = (1.7e-5, 5e8, 0.2, 0.15)


def rotorsim(case, out, repeats):
    """`rotorsim run` (CSV written): its median wall time, the summary and the time series."""
    times = []
    for _ in range(repeats):
        subprocess.run([str(ROOT / "target/release/rotorsim"), "run", "--quiet", "--force",
                        "--paper-case", case, "-o", str(out)], check=True)
        times.append(json.loads((out / "summary.json").read_text())["wall_time_s"])
    summary = json.loads((out / "summary.json").read_text())
    data = np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)
    return float(np.median(times)), summary, data


def case_run_binary():
    """Builds (if needed) rotorsim's case_run bench and returns the path of its executable."""
    msgs = subprocess.run(["cargo", "bench", "-p", "rotorsim", "--bench", "case_run", "--no-run",
                           "--message-format=json"], cwd=ROOT, check=True, capture_output=True,
                          text=True).stdout
    for line in msgs.splitlines():
        m = json.loads(line)
        if m.get("reason") == "compiler-artifact" and m.get("target", {}).get("name") == "case_run" \
                and m.get("executable"):
            return m["executable"]
    raise SystemExit("case_run: no executable in cargo's output")


def children_cpu_s():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def solver_time(binary, case, rows, repeats=5):
    """rotorsim's solver time (s), records discarded: (median wall of `repeats` runs, the
    process's CPU time over `repeats`, which includes reading the case once)."""
    env = dict(os.environ, BENCH_CASE=case, BENCH_REPEATS=str(repeats), BENCH_ROWS="1" if rows else "0")
    cpu0 = children_cpu_s()
    out = subprocess.run([binary], env=env, check=True, capture_output=True, text=True).stdout
    cpu = (children_cpu_s() - cpu0) / repeats
    m = re.search(r"median ([0-9.]+) ms", out)
    if not m:
        raise SystemExit(f"case_run: no median in {out!r}")
    return float(m.group(1)) * 1e-3, cpu


def scipy_run(method, t_end, grid, stator=None, max_step=np.inf):
    rhs = pm.make_rhs(lateral_only=False, cross_coupled=False, stator=stator)
    t0, y0, closed = 0.0, np.zeros(8), False
    ts, rs, nfev, onsets = [], [], 0, []
    while True:
        def gap(t, y, closed_):
            return np.hypot(y[2], y[3]) - STATOR[0]
        gap.terminal = True
        gap.direction = -1 if closed else 1
        sol = solve_ivp(rhs, (t0, t_end), y0, method=method, rtol=RTOL, atol=ATOL, max_step=max_step,
                        t_eval=grid[(grid >= t0) & (grid <= t_end)], args=(closed,),
                        events=gap if stator is not None else None)
        nfev += sol.nfev
        if np.asarray(sol.t).size:
            ts.append(sol.t)
            rs.append(np.hypot(sol.y[2], sol.y[3]))
        if sol.status == 1:
            t0, y0 = sol.t_events[0][0], sol.y_events[0][0]
            closed = not closed
            if closed:
                onsets.append(t0)
            continue
        break
    return np.concatenate(ts), np.concatenate(rs), nfev, onsets


def compare(name, case, binary, method, cli_time, summary, data, t_end, repeats, stator=None,
            max_step=np.inf):
    grid = data["t_s"]
    times, cpus, with_rows, no_rows = [], [], [], []
    for _ in range(repeats):
        with_rows.append(solver_time(binary, case, rows=True))
        no_rows.append(solver_time(binary, case, rows=False))
        start, cpu0 = time.perf_counter(), time.thread_time()
        t, r, nfev, onsets = scipy_run(method, t_end, grid, stator, max_step)
        times.append(time.perf_counter() - start)
        cpus.append(time.thread_time() - cpu0)
    wall, cpu = float(np.median(times)), float(np.median(cpus))
    rows_t, none_t = (float(np.median([w for w, _ in v])) for v in (with_rows, no_rows))
    rows_c, none_c = (float(np.median([c for _, c in v])) for v in (with_rows, no_rows))
    n = min(len(r), len(data["r_m"]))
    diff = float(np.max(np.abs(r[:n] - data["r_m"][:n]))) / summary["r_max_m"]
    contacts = f", contacts {len(onsets)} (rotorsim {summary['contact_count']})" if stator else ""
    print(f"{name} scipy {method} max_step={max_step}: {wall:.3f} s median of {repeats}, {nfev} rhs calls{contacts}; "
          f"max |R diff| / R_max = {diff:.1e}; rotorsim solver ({summary['solver']['rhs_calls']} rhs calls with rows) "
          f"rows formed {1e3 * rows_t:.1f} ms: {wall / rows_t:.0f}x, no rows {1e3 * none_t:.1f} ms: {wall / none_t:.0f}x "
          f"(rotorsim run with CSV {1e3 * cli_time:.1f} ms: {wall / cli_time:.0f}x); "
          f"CPU: scipy {cpu:.3f} s, rotorsim rows formed {1e3 * rows_c:.1f} ms: {cpu / rows_c:.0f}x, "
          f"no rows {1e3 * none_c:.1f} ms: {cpu / none_c:.0f}x", flush=True)


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    out = ROOT / "out" / "bench"
    out.mkdir(parents=True, exist_ok=True)
    binary = case_run_binary()
    print(f"load average at start: {os.getloadavg()}", flush=True)
    case = "fig8-torsion-stiff"
    cli_time, summary, data = rotorsim(case, out / "fig8", 5)
    for method in ("DOP853", "LSODA"):
        compare("fig8 (20 s, no rub)", case, binary, method, cli_time, summary, data, 20.0, repeats)
    case = "fig9-torsion-stiff-rub"
    cli_time, summary, data = rotorsim(case, out / "fig9", 5)
    t_stop = summary["stop_time_s"]
    for max_step in (np.inf, 1e-3):
        compare(f"fig9 (rub, to its stop at {t_stop:.3f} s)", case, binary, "DOP853", cli_time, summary, data,
                t_stop, repeats, STATOR, max_step)
    print(f"load average at end: {os.getloadavg()}")


if __name__ == "__main__":
    main()
