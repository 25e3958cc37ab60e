#!/usr/bin/env python3
"""Hand-written mutants of the model and its energy audit, applied one at a time to a clean
copy of the committed tree; for each, `cargo test --release -p rotorsim` must fail. Writes
docs/mutants.md (the mutant, what it breaks, the tests that caught it).

Usage: tools/mutants/run.py [--only NAME ...]   (about 1-2 minutes per mutant)
"""
import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

#: Where the generated table ends and the hand-run mutants of docs/mutants.md begin.
HAND_RUN = "## Tests seen failing by hand-run mutants"
ROOT = Path(__file__).resolve().parents[2]

# (name, what it breaks, file, original text, mutated text)
MUTANTS = [
    ("bearing-dissipation-dropped",
     "the bearing dissipation integrand c |Z'|^2 of the audit set to zero",
     "crates/rotorsim/src/model/system.rs",
     "None => p.lateral_damping_n_s_per_m * (xd * xd + yd * yd),",
     "None => 0.0 * p.lateral_damping_n_s_per_m * (xd * xd + yd * yd),"),
    ("torsional-dissipation-dropped",
     "the torsional dissipation integrand c_T psi'^2 of the audit set to zero",
     "crates/rotorsim/src/model/system.rs",
     "d[state::TORSIONAL_DISSIPATION] = p.torsional_damping_nm_s_per_rad * psid * psid;",
     "d[state::TORSIONAL_DISSIPATION] = 0.0 * p.torsional_damping_nm_s_per_rad * psid * psid;"),
    ("cross-coupling-work-sign-flipped",
     "the cross-coupling work integrand k_XY (X Y' - Y X') of the audit with its sign flipped",
     "crates/rotorsim/src/model/system.rs",
     "d[state::CROSS_COUPLING_WORK] = f.cross_stiffness_n_per_m * (x * yd - yy * xd);",
     "d[state::CROSS_COUPLING_WORK] = f.cross_stiffness_n_per_m * (yy * xd - x * yd);"),
    ("friction-lever-arm-wrong",
     "the friction torque's lever arm the deflection R instead of the disk radius R_D",
     "crates/rotorsim/src/model/rub.rs",
     "friction_torque_nm: -disk_radius_m * friction,",
     "friction_torque_nm: -k.r * friction,"),
    ("softening-term-missing",
     "the paper's softening -m_u e^2 theta'^2 dropped from k_psipsi",
     "crates/rotorsim/src/model/equations.rs",
     "p.torsional_stiffness_nm_per_rad - mu_ * e2 * w * w,",
     "p.torsional_stiffness_nm_per_rad,"),
    ("tam-damping-factor-2",
     "the cross-coupled damping C_XY = 2 m_f lambda Omega doubled (skew-symmetric: does no work)",
     "crates/rotorsim/src/model/bearing.rs",
     "2.0 * self.fluid_mass_kg * self.lambda * omega_rad_s",
     "4.0 * self.fluid_mass_kg * self.lambda * omega_rad_s"),
    ("contact-stiffness-10-percent",
     "the normal contact force 10% stiffer than k_s",
     "crates/rotorsim/src/model/rub.rs",
     "let normal = stator.stiffness_n_per_m * (k.r - stator.clearance_m);",
     "let normal = 1.1 * stator.stiffness_n_per_m * (k.r - stator.clearance_m);"),
    ("friction-on-the-normal-component",
     "the friction force mu F_N applied along the normal instead of the tangent",
     "crates/rotorsim/src/model/rub.rs",
     "fx_n: -normal * cos_phi + friction * sin_phi,\n            fy_n: -normal * sin_phi - friction * cos_phi,",
     "fx_n: -(normal + friction) * cos_phi,\n            fy_n: -(normal + friction) * sin_phi,"),
    ("sliding-law-sign-flipped",
     "the sliding law's friction along the sliding instead of against it",
     "crates/rotorsim/src/model/rub.rs",
     "FrictionLaw::Sliding { velocity_scale_m_s } => (v_rel / velocity_scale_m_s).tanh(),",
     "FrictionLaw::Sliding { velocity_scale_m_s } => -(v_rel / velocity_scale_m_s).tanh(),"),
    ("whirl-ignores-spin",
     "the whirl direction (dry-whip rule, contacts.csv) judged without the spin's sign",
     "crates/rotorsim/src/simulate/record.rs",
     "if (x * y_dot - y * x_dot) * spin_rad_s >= 0.0 {",
     "if (x * y_dot - y * x_dot) * spin_rad_s.abs() >= 0.0 {"),
]


def failed_tests(output: str):
    return sorted(set(re.findall(r"^test (\S+) \.\.\. FAILED$", output, re.M)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="*", help="run only these mutants")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="rotorsim-mutants-"))
    tree = work / "tree"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(tree)], check=True)
    target = ROOT / "target" / "mutants"
    rows = []
    for name, what, path, old, new in MUTANTS:
        if args.only and name not in args.only:
            continue
        file = tree / path
        text = file.read_text()
        if text.count(old) != 1:
            sys.exit(f"{name}: the original text occurs {text.count(old)} times in {path}; "
                     "update the mutant to the current code")
        file.write_text(text.replace(old, new))
        print(f"[{name}] cargo test ...", flush=True)
        proc = subprocess.run(
            ["cargo", "test", "--release", "-p", "rotorsim", "--no-fail-fast"],
            cwd=tree, capture_output=True, text=True,
            env={**__import__("os").environ, "CARGO_TARGET_DIR": str(target)})
        out = proc.stdout + proc.stderr
        caught = failed_tests(out)
        compiled = "could not compile" not in out
        file.write_text(text)
        status = "caught" if caught else ("did not compile" if not compiled else "SURVIVED")
        print(f"[{name}] {status}: {', '.join(caught) or '-'}", flush=True)
        rows.append((name, what, path, status, caught))
    shutil.rmtree(work, ignore_errors=True)
    lines = [
        "# Mutants: each break of the model must fail `cargo test`",
        "",
        "Generated by `tools/mutants/run.py` (hand-written mutants, applied one at a time to a",
        "clean copy of the committed tree; `cargo test --release -p rotorsim` run for each).",
        "A mutant that survives is a physics error the tests cannot see.",
        "",
        "| mutant | what it breaks | file | result | tests that failed |",
        "|---|---|---|---|---|",
    ]
    for name, what, path, status, caught in rows:
        tests = ", ".join(f"`{t}`" for t in caught) or "-"
        lines.append(f"| {name} | {what} | `{path}` | {status} | {tests} |")
    survived = [r[0] for r in rows if r[3] != "caught"]
    lines += ["", f"{len(rows) - len(survived)} of {len(rows)} mutants caught."]
    if not args.only:
        doc = ROOT / "docs" / "mutants.md"
        # The hand-run section below HAND_RUN is kept as it is.
        kept = (doc.read_text() if doc.exists() else "").partition(HAND_RUN)
        tail = kept[1] + kept[2] if kept[1] else ""
        doc.write_text("\n".join(lines) + "\n" + ("\n" + tail if tail else ""))
    print("\n".join(lines))
    sys.exit(1 if survived else 0)


if __name__ == "__main__":
    main()
