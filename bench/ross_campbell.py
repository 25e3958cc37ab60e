"""ROSS 2.3's run_campbell on validation/fe_rotors/fifty_elements.toml: 101 speeds from 0 to
10 000 rpm (rotorsim's 100 intervals), ROSS's default frequencies=6 (its sparse ARPACK solve
of the lowest modes at each speed), medians of repeats of wall and process CPU time, one BLAS
thread. Prints one JSON line. Used by bench/campbell_vs_ross.sh."""
import json
import os
import statistics
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "validation", "fe_rotors"))
import ross_modes  # noqa: E402


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    rotor = ross_modes.build_rotor(ross_modes.load_case("fifty_elements"))
    speeds = np.linspace(0.0, 10000 * np.pi / 30, 101)
    rotor.run_campbell(speeds[:3])  # warm-up (numba JIT)
    wall, cpu = [], []
    load_before = os.getloadavg()[0]
    for _ in range(repeats):
        if hasattr(rotor.run_modal, "cache_clear"):
            rotor.run_modal.cache_clear()
        t0, c0 = time.perf_counter(), time.process_time()
        rotor.run_campbell(speeds)
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    print(json.dumps({
        "ross_run_campbell_median_wall_s": statistics.median(wall),
        "ross_run_campbell_median_cpu_s": statistics.median(cpu),
        "ross_repeats": repeats,
        "ross_speeds": len(speeds),
        "load_average_1min": [load_before, os.getloadavg()[0]],
    }))


if __name__ == "__main__":
    main()
