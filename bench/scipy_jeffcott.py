"""The ode crate's Jeffcott rub benchmark, solved with scipy's solve_ivp for comparison.

Same problem as crates/ode/benches/jeffcott_rub.rs: a damped Jeffcott rotor (16.47 kg,
5e5 N/m, damping ratio 0.0175, unbalance 1.5e-5 kg m at 174.2 rad/s) inside a stator
(clearance 2.6e-5 m, 5e8 N/m, friction 0.2), kicked at 0.004 m/s, over 2 s, rtol 1e-8,
atol 1e-14, output every 1 ms. The contact mode is switched at every located onset and
release (terminal events, restart), as the Rust driver does.

Usage: bench/.venv/bin/python bench/scipy_jeffcott.py [repeats]
"""
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

M, K = 16.47, 5e5
C = 2 * 0.0175 * np.sqrt(K * M)
UNB, W = 1.5e-5, 174.2
DELTA, KS, MU = 2.6e-5, 5e8, 0.2


def rhs(t, y, closed):
    x, yy, vx, vy = y
    f = UNB * W * W
    fx = f * np.cos(W * t) - K * x - C * vx
    fy = f * np.sin(W * t) - K * yy - C * vy
    if closed:
        r = np.hypot(x, yy)
        s = KS * (r - DELTA) / r
        fx += s * (-x + MU * yy)
        fy += s * (-MU * x - yy)
    return [vx, vy, fx / M, fy / M]


def make_gap(closed):
    """Switching function R - Delta, watching only the crossing that changes the mode."""
    def gap(t, y, closed_):
        return np.hypot(y[0], y[1]) - DELTA
    gap.terminal = True
    gap.direction = -1 if closed else 1
    return gap


def run(method="DOP853", rtol=1e-8, atol=1e-14, t_end=2.0, max_step=np.inf):
    t0, y0, closed = 0.0, [0.0, 0.0, 0.004, 0.0], False
    grid = np.arange(0.0, t_end + 5e-10, 1e-3)
    onsets, nfev = [], 0
    while t0 < t_end:
        ts = grid[(grid >= t0) & (grid <= t_end)]
        sol = solve_ivp(rhs, (t0, t_end), y0, method=method, rtol=rtol, atol=atol, max_step=max_step,
                        events=make_gap(closed), args=(closed,), t_eval=ts)
        nfev += sol.nfev
        if sol.status == 1 and sol.t_events[0].size:
            t0 = sol.t_events[0][0]
            y0 = sol.y_events[0][0]
            closed = not closed
            if closed:
                onsets.append(t0)
            continue
        break
    r_end = float(np.hypot(y0[0], y0[1])) if sol.status == 1 else float(np.hypot(sol.y[0, -1], sol.y[1, -1]))
    return onsets, nfev, r_end


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    # Without a step limit, solve_ivp checks the event only at step ends and misses contacts
    # shorter than a step (it finds 10 of the 14); max_step = 1e-3 s finds all 14.
    for max_step in (np.inf, 1e-3):
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            onsets, nfev, r_end = run(max_step=max_step)
            times.append(time.perf_counter() - start)
        print(f"scipy solve_ivp DOP853 max_step={max_step}: median {1e3 * float(np.median(times)):.1f} ms "
              f"over {repeats} runs; contacts {len(onsets)}, rhs calls {nfev}, R(2 s) = {r_end:.6e} m")


if __name__ == "__main__":
    main()
