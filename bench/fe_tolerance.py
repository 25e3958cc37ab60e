"""The finite-element start-up's integration error against the tolerance: each example rotor
run at several rtol and at a tight reference (rtol 1e-11, same model and cutoff), and the
differences in R_max, its time, psi_max, the first contact time and the contact count, with the
energy audit's residual (relative to its vibration scale) and the CPU time. The integration
error is set beside the reduction's (the default cutoff against the full-order model, the
`--full` column), so that a tolerance can be chosen whose error is far below the model's.

    python3 bench/fe_tolerance.py [BINARY] [--full] [--rtol 1e-5,1e-6,...] [--case NAME ...]
"""
import argparse, json, os, resource, subprocess, sys, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("binary", nargs="?", default="target/release/rotorsim")
ap.add_argument("--rtol", default="1e-5,1e-6,1e-7,1e-8,1e-9")
ap.add_argument("--reference-rtol", default="1e-11")
ap.add_argument("--case", action="append")
ap.add_argument("--full", action="store_true", help="also the full-order model at the reference rtol")
ap.add_argument("--set", action="append", default=[], help="override passed to every run")
args = ap.parse_args()
cases = args.case or ["jeffcott-fe", "jeffcott-fe-rub", "two-disk", "two-disk-rub", "compressor"]
tmp = tempfile.mkdtemp()


def run(case, rtol, extra=()):
    out = os.path.join(tmp, f"{case}-{rtol}-{len(extra)}")
    cmd = [args.binary, "run", f"examples/rotors/{case}.toml", "-q", "--force", "-o", out,
           "--set", f"solver.rtol={rtol}"]
    for s in list(args.set) + list(extra):
        cmd += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before
    s = json.load(open(os.path.join(out, "summary.json")))
    s["cpu_s"] = cpu
    return s


def rel(a, b):
    if a is None or b is None:
        return None if a is b else float("inf")
    return abs(a - b) / max(abs(b), 1e-300)


def fmt(x):
    return "-" if x is None else f"{x:.1e}"


print("| case | rtol | steps | CPU s | R_max | t(R_max) | psi_max | first contact | contacts | audit |")
print("|---|---|---|---|---|---|---|---|---|---|")
for case in cases:
    ref = run(case, args.reference_rtol)
    rows = []
    if args.full:
        rows.append(("full order", run(case, args.reference_rtol, ['solver.reduction="none"'])))
    rows += [(r, run(case, r)) for r in args.rtol.split(",")]
    rows.append((f"{args.reference_rtol} (ref)", ref))
    for label, s in rows:
        e = s["energy"]
        print(f"| {case} | {label} | {s['solver']['steps']} | {s['cpu_s']:.2f} | "
              f"{fmt(rel(s['r_max_m'], ref['r_max_m']))} | {fmt(rel(s['t_at_r_max_s'], ref['t_at_r_max_s']))} | "
              f"{fmt(rel(s['psi_max_abs_rad'], ref['psi_max_abs_rad']))} | "
              f"{fmt(rel(s['first_contact_time_s'], ref['first_contact_time_s']))} | "
              f"{s['contact_count']} | {fmt(abs(e['residual_j']) / e['vibration_scale_j'])} |")
    sys.stdout.flush()
