"""rotorsim's finite-element start-up at prescribed speed against ROSS 2.3's time response.

The rotor: a finite-element case file of rotorsim (default examples/rotors/two-disk.toml, with
both disks' unbalance in phase so that the run-up excites the first bending mode, about 96 rad/s
forward at 1000 rpm in ROSS's run_modal), built in ROSS by validation/fe_rotors/ross_modes.py's
mapping (Timoshenko ShaftElement with shear, rotary inertia and gyroscopics, DiskElement from
geometry, the bearings' scalar coefficients). ROSS has no motor or coupling: its torsion is
decoupled from the lateral motion and the speed is prescribed, which is what rotorsim's
`drive.profile = "prescribed-speed"` also does (theta(t) of the ramp imposed on the motor;
rotorsim keeps the motor, coupling and torsion, which move the unbalance angle by psi only).

The run-up: a linear ramp from `--from-rpm` to `--to-rpm` over `--ramp-s`, simulated to the end
of the ramp (no kink in the speed, so ROSS's np.gradient acceleration is exact). ROSS's force is
its own unbalance_force_over_time (m e (w^2 cos phi + alpha sin phi), ...) at every disk with
an unbalance, integrated by run_time_response (Newmark, average acceleration, since the speed is
an array). Its step starts at `--dt0` and is halved until R_max (the largest |(x, y)| of the
disk nodes over the run) changes by under 1e-3 relative; that converged step is then timed
(median of `--repeats` rounds). rotorsim runs the same case and ramp (`rotorsim run`, DOP853
with the case's solver settings, 1 ms output), timed as summary.json's wall_time_s (median of
`--rotorsim-repeats` runs in each round, the rounds interleaved with ROSS's runs),
R_max per disk node from timeseries.csv. Prints one JSON document.

rotorsim's counterpart of ROSS's step ladder is its modal cutoff (`--cutoff-ladder`, on by
default): the run at full order (`solver.reduction = "none"`) is the reference, and the cutoff
is halved from the case's own (10 000 rad/s by default) with the gyroscopic residual on, as long
as R_max stays within 1e-3 of the full order; the lowest such cutoff is timed beside the case's
own settings. Both ratios are reported; the target is read at the converged cutoff, as ROSS's
is at its converged step.

Usage (from the repository root, after `cargo build --release` and bench/setup_ross_venv.sh):
    OPENBLAS_NUM_THREADS=1 bench/.venv-ross/bin/python bench/fe_transient_vs_ross.py
or bench/fe_transient_vs_ross.sh, which does all of it.
"""
import argparse
import copy
import csv
import json
import os
import re
import statistics
import subprocess
import sys
import time
import tomllib
import warnings
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "validation" / "fe_rotors"))
warnings.filterwarnings("ignore")
import ross_modes  # noqa: E402  (the case-file -> ROSS rotor mapping)

RPM = np.pi / 30.0
CONVERGED = 1e-3  # relative change of ROSS's R_max between halvings
AGREEMENT = 1e-2  # R_max, ROSS against rotorsim
TARGET_RATIO = 100.0  # rotorsim at least this much faster per simulated second


def apply_overrides(case, sets):
    """`disk[1].unbalance_phase_rad=0.0`-style overrides on the parsed case (tables of arrays by
    index, then a field), the subset of --set this comparison needs."""
    case = copy.deepcopy(case)
    for s in sets:
        key, value = s.split("=", 1)
        m = re.fullmatch(r"(\w+)\[(\d+)\]\.(\w+)", key.strip())
        if not m:
            raise SystemExit(f"--set {s}: only table[i].field keys are mapped to ROSS here")
        case[m[1]][int(m[2])][m[3]] = float(value)
    return case


def unbalances(case):
    """(node, kg m, phase rad) of every disk with an unbalance."""
    return [(d["node"], d["unbalance_kg_m"], d.get("unbalance_phase_rad", 0.0))
            for d in case.get("disk", []) if d.get("unbalance_kg_m", 0.0) != 0.0]


def ross_run(rotor, unb, speed_of_t, t_end, dt):
    """ROSS's time response on a grid of step dt: (R_max per disk node, wall s of the solve)."""
    n = int(round(t_end / dt))
    t = np.linspace(0.0, n * dt, n + 1)
    speed = speed_of_t(t)
    nodes = [u[0] for u in unb]
    F = rotor.unbalance_force_over_time(nodes, [u[1] for u in unb], [u[2] for u in unb], speed, t).T
    start = time.perf_counter()
    import contextlib
    import io
    with contextlib.redirect_stdout(io.StringIO()):  # ROSS prints "Running direct method"
        res = rotor.run_time_response(speed, F, t)
    wall = time.perf_counter() - start
    r_max = {}
    for node in nodes:
        i = rotor.number_dof * node
        r_max[node] = float(np.max(np.hypot(res.yout[:, i], res.yout[:, i + 1])))
    return r_max, wall


def rotorsim_run(cli, case_path, sets, args, out):
    """rotorsim run of the case at the prescribed ramp: (R_max per disk node from
    timeseries.csv, summary, wall s) per repeat; None and the message if the run is refused."""
    cmd = [str(cli), "run", str(case_path), "--quiet", "--force", "-o", str(out),
           "--set", f'drive.profile="{args.rotorsim_profile}"',
           "--set", f"drive.initial_speed_rpm={args.from_rpm}",
           "--set", f"drive.target_speed_rpm={args.to_rpm}",
           "--set", f"drive.ramp_time_s={args.ramp_s}",
           "--set", f"solver.end_time_s={args.ramp_s}"]
    for s in sets + args.rotorsim_set:
        cmd += ["--set", s]
    walls = []
    for _ in range(args.repeats):
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            return None, (p.stderr.strip().splitlines() or ["(no message)"])[-1], cmd
        walls.append(json.loads((out / "summary.json").read_text())["wall_time_s"])
    summary = json.loads((out / "summary.json").read_text())
    with open(out / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    r_max = {}
    for key in rows[0]:
        m = re.fullmatch(r"r_node(\d+)_m", key)
        if m:
            r_max[int(m[1])] = max(float(r[key]) for r in rows)
    return {"r_max_m_by_node": r_max, "summary_r_max_m": summary["r_max_m"], "wall_s": walls,
            "solver": summary["solver"], "outcome": summary["outcome"]}, None, cmd


def emit(report, out):
    """The report on stdout and in out/.../report.json (ROSS's import prints to stdout too)."""
    text = json.dumps(report, indent=2)
    out.mkdir(parents=True, exist_ok=True)
    (out / "report.json").write_text(text + "\n")
    print(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--case", default="examples/rotors/two-disk.toml")
    ap.add_argument("--set", action="append", default=None,
                    help="override for both codes (default: disk[1].unbalance_phase_rad=0.0)")
    ap.add_argument("--rotorsim-set", action="append", default=[], help="override for rotorsim only")
    ap.add_argument("--rotorsim-profile", default="prescribed-speed",
                    help="rotorsim's drive; anything but prescribed-speed (e.g. ramp, the open-loop "
                         "torque J dOmega/dt) only approximates ROSS's prescribed speed")
    ap.add_argument("--from-rpm", type=float, default=0.0)
    ap.add_argument("--to-rpm", type=float, default=1500.0)
    ap.add_argument("--ramp-s", type=float, default=3.0)
    ap.add_argument("--dt0", type=float, default=2e-3, help="ROSS's first step (s)")
    ap.add_argument("--repeats", type=int, default=5, help="timing rounds (one ROSS run each)")
    ap.add_argument("--rotorsim-repeats", type=int, default=3, help="rotorsim runs per round")
    ap.add_argument("--cli", default=str(ROOT / "target" / "release" / "rotorsim"))
    ap.add_argument("--cutoff-ladder", action=argparse.BooleanOptionalAction, default=True,
                    help="also time rotorsim at the lowest modal cutoff within 1e-3 of its full order")
    args = ap.parse_args()
    sets = args.set if args.set is not None else ["disk[1].unbalance_phase_rad=0.0"]
    case_path = (ROOT / args.case).resolve()
    case = apply_overrides(tomllib.loads(case_path.read_text()), sets)
    rotor = ross_modes.build_rotor(case)
    unb = unbalances(case)
    w0, w1, T = args.from_rpm * RPM, args.to_rpm * RPM, args.ramp_s

    def speed_of_t(t):
        return w0 + (w1 - w0) * np.clip(t / T, 0.0, 1.0)

    # ROSS: halve the step until R_max settles.
    ladder = []
    dt, previous = args.dt0, None
    while True:
        r, wall = ross_run(rotor, unb, speed_of_t, T, dt)
        r_all = max(r.values())
        change = None if previous is None else abs(r_all - previous) / r_all
        ladder.append({"dt_s": dt, "r_max_m": r_all, "r_max_m_by_node": r, "wall_s": wall,
                       "relative_change": change})
        print(json.dumps(ladder[-1]), file=sys.stderr)
        if change is not None and change < CONVERGED:
            break
        if dt < 1e-6:
            raise SystemExit("ROSS's R_max did not settle down to dt = 1e-6 s")
        previous, dt = r_all, dt / 2
    ross = {"converged_dt_s": dt, "r_max_m": ladder[-1]["r_max_m"],
            "r_max_m_by_node": ladder[-1]["r_max_m_by_node"], "ladder": ladder}

    out = ROOT / "out" / "bench-fe-transient-vs-ross"
    report = {"case": args.case, "rotorsim_profile": args.rotorsim_profile, "overrides_both": sets,
              "run_up_rpm": [args.from_rpm, args.to_rpm], "ramp_s": T, "ross": ross}
    runs = {"case_settings": []}
    if args.cutoff_ladder:
        cut_ladder, chosen = cutoff_ladder(args, case_path, case, sets, out)
        report["rotorsim_cutoff_ladder"] = cut_ladder
        runs["converged_cutoff"] = chosen
    # The timing, in rounds so that both codes see the same load: per round one ROSS run at
    # its converged step, then each rotorsim setting `--rotorsim-repeats` times.
    ross_walls = []
    results = {name: None for name in runs}
    for _ in range(args.repeats):
        ross_walls.append(ross_run(rotor, unb, speed_of_t, T, dt)[1])
        for name, extra in runs.items():
            one = argparse.Namespace(**{**vars(args), "repeats": args.rotorsim_repeats})
            rs_result, refused, cmd = rotorsim_run(args.cli, case_path, sets + extra, one, out)
            if rs_result is None:
                report[f"rotorsim_{name}"] = {"refused": refused, "command": " ".join(cmd)}
                emit(report, out)
                sys.exit(3)
            round_median = statistics.median(rs_result["wall_s"])
            if results[name] is None:
                rs_result["round_median_wall_s"] = []
                results[name] = (rs_result, cmd)
            else:
                results[name][0]["wall_s"] += rs_result["wall_s"]
            results[name][0]["round_median_wall_s"].append(round_median)
    ross.update({"wall_s": ross_walls, "median_wall_s": statistics.median(ross_walls),
                 "per_simulated_s": statistics.median(ross_walls) / T})
    for name, (rs_result, cmd) in results.items():
        med = statistics.median(rs_result["wall_s"])
        rs_result["median_wall_s"] = med
        rs_result["per_simulated_s"] = med / T
        rs_result["command"] = " ".join(cmd)
        rel = {n: abs(rs_result["r_max_m_by_node"][n] - ross["r_max_m_by_node"][n]) / ross["r_max_m_by_node"][n]
               for n in ross["r_max_m_by_node"]}
        ratio = ross["per_simulated_s"] / rs_result["per_simulated_s"]
        rs_result["ratio_by_round"] = [r / m for r, m in zip(ross_walls, rs_result["round_median_wall_s"])]
        rs_result["comparison"] = {
            "r_max_relative_difference_by_node": rel,
            "r_max_within_1_percent": all(v < AGREEMENT for v in rel.values()),
            "ross_over_rotorsim_per_simulated_s": ratio,
            "rotorsim_at_least_100x_faster": ratio >= TARGET_RATIO,
        }
        report[f"rotorsim_{name}"] = rs_result
    judged = report["rotorsim_converged_cutoff" if args.cutoff_ladder else "rotorsim_case_settings"]
    report["comparison"] = judged["comparison"]
    emit(report, out)
    ok = report["comparison"]["r_max_within_1_percent"] and report["comparison"]["rotorsim_at_least_100x_faster"]
    sys.exit(0 if ok else 1)


def cutoff_ladder(args, case_path, case, sets, out):
    """rotorsim's modal cutoff halved from the case's own, with the gyroscopic residual, while
    R_max (the largest over the disk nodes) stays within CONVERGED of the full-order run: the
    ladder, and the --set list of the lowest cutoff that does."""
    one = argparse.Namespace(**{**vars(args), "repeats": 1})
    full, refused, cmd = rotorsim_run(args.cli, case_path, sets + ['solver.reduction="none"'], one, out)
    if full is None:
        raise SystemExit(f"the full-order rotorsim run was refused: {refused}")
    reference = max(full["r_max_m_by_node"].values())
    ladder = [{"reduction": "none", "r_max_m": reference, "wall_s": full["wall_s"][0],
               "steps": full["solver"]["steps"]}]
    cutoff = case.get("solver", {}).get("modal_cutoff_rad_s", 10_000.0)
    chosen = None
    while cutoff > 1.0:
        extra = [f"solver.modal_cutoff_rad_s={cutoff}", "solver.gyroscopic_correction=true"]
        r, refused, _ = rotorsim_run(args.cli, case_path, sets + extra, one, out)
        if r is None:
            ladder.append({"modal_cutoff_rad_s": cutoff, "refused": refused})
            break
        r_all = max(r["r_max_m_by_node"].values())
        error = abs(r_all - reference) / reference
        ladder.append({"modal_cutoff_rad_s": cutoff, "r_max_m": r_all, "error_against_full_order": error,
                       "wall_s": r["wall_s"][0], "steps": r["solver"]["steps"]})
        print(json.dumps(ladder[-1]), file=sys.stderr)
        if error >= CONVERGED:
            break
        chosen, cutoff = extra, cutoff / 2
    if chosen is None:
        raise SystemExit("even the case's own cutoff is not within 1e-3 of the full order")
    return ladder, chosen


if __name__ == "__main__":
    main()
