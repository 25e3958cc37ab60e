"""rotorsim against ROSS on the rub problem ROSS can pose: a Jeffcott-like rotor with its speed
prescribed (ROSS cannot solve for the speed).

ROSS model: a light shaft (density 1 kg/m^3) of 1 m on rigid bearings, sized for a midspan
stiffness of 5e5 N/m, a 16.47 kg disk at midspan, a damper of 2 zeta sqrt(k m) (zeta 0.0175) at
the disk, unbalance 1.5e-5 kg m, and ross.Rubbing at the disk (clearance 2.0e-5 m, below the 2.6e-5 m steady peak, contact
stiffness 5e8 N/m, no contact damping, friction 0.2), integrated by ROSS's Newmark scheme at
dt = 1e-5 s (the contact period is 1.1 ms). rotorsim: the lateral model with the same data and
the speed prescribed (drive.profile = "prescribed-speed").

Usage (from the repository root, after cargo build --release and bench/setup_ross_venv.sh):
    bench/.venv-ross/bin/python bench/ross_jeffcott.py [simulated_seconds]
"""
import json
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np

warnings.filterwarnings("ignore")
import ross as rs  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
M, K, ZETA, UNB = 16.47, 5e5, 0.0175, 1.5e-5
CLEARANCE, KS, MU = 2.0e-5, 5e8, 0.2
DT = 1e-5


def ross_rotor():
    mat = rs.Material(name="light_steel", rho=1.0, E=2.1e11, G_s=8.1e10)
    length, n_el = 1.0, 4
    inertia = K * length**3 / (48 * 2.1e11)
    d = (64 * inertia / np.pi) ** 0.25
    shaft = [rs.ShaftElement(L=length / n_el, idl=0.0, odl=d, material=mat, n=i) for i in range(n_el)]
    disk = rs.DiskElement(n=n_el // 2, m=M, Id=0.09305, Ip=0.1861)
    c = 2 * ZETA * np.sqrt(K * (M + 1e-4))
    bearings = [
        rs.BearingElement(n=0, kxx=1e10, kyy=1e10, cxx=0),
        rs.BearingElement(n=n_el, kxx=1e10, kyy=1e10, cxx=0),
        rs.BearingElement(n=n_el // 2, kxx=0.0, kyy=0.0, cxx=c, cyy=c, tag="damper"),
    ]
    return rs.Rotor(shaft, [disk], bearings), n_el // 2


def ross_run(speed_of_t, t_end):
    rotor, node = ross_rotor()
    fault = rs.Rubbing(rotor, n=node, distance=CLEARANCE, contact_stiffness=KS, contact_damping=0.0, friction_coeff=MU)
    t = np.arange(0.0, t_end, DT)
    speed = speed_of_t(t)
    start = time.perf_counter()
    res = fault.run(node=[node], unb_magnitude=[UNB], unb_phase=[0.0], speed=speed, t=t)
    wall = time.perf_counter() - start
    dof = rotor.number_dof * node
    x, y = res.yout[:, dof], res.yout[:, dof + 1]
    r = np.hypot(x, y)
    contacts = int(np.sum((r[1:] >= CLEARANCE) & (r[:-1] < CLEARANCE)))
    return wall, float(r.max()), contacts, float(np.min(np.linalg.eigvals(np.eye(1))))


def rotorsim_run(sets, t_end, out):
    args = [str(ROOT / "target/release/rotorsim"), "run", "--quiet", "--force", "--paper-case", "fig6-lateral-rub",
            "-o", str(out), "--set", "drive.profile=\"prescribed-speed\"", "--set", f"solver.end_time_s={t_end}",
            "--set", f"stator.clearance_m={CLEARANCE}"]
    for s in sets:
        args += ["--set", s]
    times = []
    for _ in range(5):
        subprocess.run(args, check=True)
        times.append(json.loads((out / "summary.json").read_text())["wall_time_s"])
    s = json.loads((out / "summary.json").read_text())
    return float(np.median(times)), s


def main():
    t_end = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
    out = ROOT / "out" / "bench"
    w = 174.2
    rpm = w * 30 / np.pi
    scenarios = [
        ("constant speed 174.2 rad/s", lambda t: np.full_like(t, w),
         [f"drive.target_speed_rpm={rpm}", f"drive.initial_speed_rpm={rpm}", "drive.ramp_time_s=0"]),
        ("run-up 150 -> 200 rad/s", lambda t: 150.0 + 50.0 * t / t_end,
         [f"drive.target_speed_rpm={200 * 30 / np.pi}", f"drive.initial_speed_rpm={150 * 30 / np.pi}", f"drive.ramp_time_s={t_end}"]),
    ]
    for name, speed, sets in scenarios:
        ross_wall, ross_rmax, ross_contacts, _ = ross_run(speed, t_end)
        rs_wall, s = rotorsim_run(sets, t_end, out / "ross-compare")
        print(f"{name}, {t_end} s simulated: ROSS {ross_wall:.1f} s ({ross_wall / t_end:.1f} s per simulated s), "
              f"R_max {ross_rmax:.4e} m, contacts {ross_contacts}; rotorsim {1e3 * rs_wall:.2f} ms "
              f"({1e3 * rs_wall / t_end:.2f} ms per simulated s), R_max {s['r_max_m']:.4e} m, contacts {s['contact_count']}, "
              f"outcome {s['outcome']}; ratio {ross_wall / rs_wall:.0f}x")


if __name__ == "__main__":
    main()
