"""ROSS 2.3 reference numbers for rotorsim's linear analyses on the part-1 rotors (issue 13).

For each rotor of ross_modes.py: the damped natural frequencies (Im lambda), natural frequencies
(|lambda|) and log decrements of the lowest lateral and torsional modes at 10 speeds from 0 to
10 000 rpm (Rotor.run_modal, dense, axial modes filtered out as in ross_modes.py), and the
steady unbalance response (Rotor.run_unbalance_response) at 40 speeds for one unbalance, at
two nodes (x and y: amplitude |q| and phase angle(q)). Also the wall time of ROSS's
run_campbell over 100 speeds on the 50-element rotor, for the benchmark.

Writes ross_linear.json. Usage (from the repository root): validation/fe_rotors/run_ross_linear.sh
"""
import json
import os
import statistics
import sys
import time
import warnings

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import numpy as np  # noqa: E402

warnings.filterwarnings("ignore")
import ross as rs  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ross_modes import HERE, build_rotor, load_case, family_fractions, RPM  # noqa: E402

CAMPBELL_SPEEDS_RPM = [float(s) for s in np.linspace(0.0, 10000.0, 10)]
N_MODES = 8
# (rotor, unbalance node, magnitude kg m, phase rad, probe nodes); the response speeds
UNBALANCE = {
    "two_disk_isotropic": (2, 1e-4, 0.0, [2, 4]),
    "overhung_disk": (11, 2e-4, 0.5, [11, 4]),
    "stepped_hollow_anisotropic": (7, 1.5e-4, -0.3, [7, 4]),
}
RESPONSE_SPEEDS_RPM = [float(s) for s in np.linspace(100.0, 12000.0, 40)]


def campbell_rows(rotor):
    n_nodes = len(rotor.nodes)
    rows = []
    for s in CAMPBELL_SPEEDS_RPM:
        rotor.run_modal.cache_clear()
        modal = rotor.run_modal(speed=s * RPM, num_modes=4 * rotor.ndof, sparse=False)
        modes = []
        for i in range(len(modal.wn)):
            if modal.wd[i] <= 0:
                continue
            fr = family_fractions(modal.evectors[:, i], n_nodes)
            family = max(fr, key=fr.get)
            if family == "axial":
                continue
            modes.append({"wn_rad_s": float(modal.wn[i]), "wd_rad_s": float(modal.wd[i]),
                          "log_dec": float(modal.log_dec[i]), "family": family})
        modes.sort(key=lambda m: m["wn_rad_s"])
        rows.append({"speed_rpm": s, "speed_rad_s": s * RPM, "modes": modes[:N_MODES]})
    return rows


def unbalance(rotor, node, magnitude, phase, probes):
    omega = np.array(RESPONSE_SPEEDS_RPM) * RPM
    res = rotor.run_unbalance_response(node, magnitude, phase, omega)
    out = []
    for p in probes:
        q = {}
        for name, off in (("x", 0), ("y", 1)):
            r = res.forced_resp[6 * p + off, :]
            q[name] = {"amplitude_m": np.abs(r).tolist(), "phase_rad": np.angle(r).tolist()}
        out.append({"node": p, **q})
    return {"node": node, "magnitude_kg_m": magnitude, "phase_rad": phase,
            "speeds_rpm": RESPONSE_SPEEDS_RPM, "probes": out}


def campbell_timing(repeats=3):
    rotor = build_rotor(load_case("fifty_elements"))
    speeds = np.linspace(0.0, 10000.0, 100) * RPM
    rotor.run_campbell(speeds[:2], frequencies=6)  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        rotor.run_campbell(speeds, frequencies=6)
        times.append(time.perf_counter() - t0)
    return {"case": "fifty_elements.toml", "speeds": 100, "ndof": rotor.ndof, "frequencies": 6,
            "median_s": statistics.median(times), "min_s": min(times), "repeats": repeats,
            "load_average_1min": os.getloadavg()[0],
            "what": "Rotor.run_campbell(np.linspace(0, 10000 rpm, 100), frequencies=6): ROSS's default "
                    "(ARPACK) eigen solve per speed, one OpenBLAS thread"}


def main():
    rotors = {}
    for name, (node, mag, ph, probes) in UNBALANCE.items():
        rotor = build_rotor(load_case(name))
        rotors[name] = {"file": f"{name}.toml", "campbell": campbell_rows(rotor),
                        "unbalance_response": unbalance(rotor, node, mag, ph, probes)}
        first = rotors[name]["campbell"][-1]["modes"][:4]
        print(name, "at 10000 rpm wd:", ", ".join(f"{m['wd_rad_s']:.3f}" for m in first))
    out = {
        "ross_version": rs.__version__,
        "generated_by": "validation/fe_rotors/ross_linear.py",
        "definitions": {
            "campbell": "per speed, the N lowest non-axial modes by wn from run_modal(sparse=False) "
                        "(Im lambda > 0): wn = |lambda|, wd = Im lambda, log_dec; family lateral or torsional",
            "unbalance_response": "run_unbalance_response(node, magnitude, phase, omega): the force "
                                  "magnitude omega^2 e^{i phase} in x and -i magnitude omega^2 e^{i phase} "
                                  "in y at the node, steady response (K - w^2 M + i w (C + w G)) q = F "
                                  "with K, C at w; amplitude |q|, phase angle(q) at probe nodes",
        },
        "rotors": rotors,
        "campbell_timing": campbell_timing(),
    }
    (HERE / "ross_linear.json").write_text(json.dumps(out, indent=1) + "\n")
    print("campbell 100 speeds, 50 elements:", f"{out['campbell_timing']['median_s']:.2f} s")
    print("wrote ross_linear.json")


if __name__ == "__main__":
    sys.exit(main())
