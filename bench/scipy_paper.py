"""rotorsim against scipy's solve_ivp on the paper's fig8 start-up and the fig9 rub case.

The scipy side integrates the independent Python model of validation/paper_model.py at the
same tolerances as rotorsim (rtol 1e-9 and the same per-component atol), output every 1 ms,
and, for fig9, with the contact switched at terminal events. Without a step limit solve_ivp
only sees a contact whose excursion straddles a step end; max_step is set to what it needs to
find every contact rotorsim finds.

Usage (from the repository root, after cargo build --release and bench/setup_venv.sh):
    bench/.venv/bin/python bench/scipy_paper.py [repeats]
"""
import json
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
    times = []
    for _ in range(repeats):
        subprocess.run([str(ROOT / "target/release/rotorsim"), "run", "--quiet", "--force",
                        "--paper-case", case, "-o", str(out)], check=True)
        times.append(json.loads((out / "summary.json").read_text())["wall_time_s"])
    summary = json.loads((out / "summary.json").read_text())
    data = np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)
    return float(np.median(times)), summary, data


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


def compare(name, method, rs_time, summary, data, t_end, repeats, stator=None, max_step=np.inf):
    grid = data["t_s"]
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        t, r, nfev, onsets = scipy_run(method, t_end, grid, stator, max_step)
        times.append(time.perf_counter() - start)
    wall = float(np.median(times))
    n = min(len(r), len(data["r_m"]))
    diff = float(np.max(np.abs(r[:n] - data["r_m"][:n]))) / summary["r_max_m"]
    contacts = f", contacts {len(onsets)} (rotorsim {summary['contact_count']})" if stator else ""
    print(f"{name} scipy {method} max_step={max_step}: {wall:.2f} s median of {repeats}, {nfev} rhs calls{contacts}; "
          f"max |R diff| / R_max = {diff:.1e}; rotorsim {1e3 * rs_time:.1f} ms "
          f"({summary['solver']['rhs_calls']} rhs calls): {wall / rs_time:.0f}x")


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    out = ROOT / "out" / "bench"
    out.mkdir(parents=True, exist_ok=True)
    rs_time, summary, data = rotorsim("fig8-torsion-stiff", out / "fig8", 5)
    for method in ("DOP853", "LSODA"):
        compare("fig8 (20 s, no rub)", method, rs_time, summary, data, 20.0, repeats)
    rs_time, summary, data = rotorsim("fig9-torsion-stiff-rub", out / "fig9", 5)
    t_stop = summary["stop_time_s"]
    for max_step in (np.inf, 1e-3):
        compare(f"fig9 (rub, to its stop at {t_stop:.3f} s)", "DOP853", rs_time, summary, data, t_stop, repeats, STATOR, max_step)


if __name__ == "__main__":
    main()
