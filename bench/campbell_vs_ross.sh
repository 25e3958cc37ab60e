#!/usr/bin/env bash
# The 100-speed Campbell diagram (0 to 10 000 rpm) of the 50-element rotor
# (validation/fe_rotors/fifty_elements.toml, 255 DOFs, 510 states): rotorsim at full order and
# on its 40-mode modal basis (cargo bench --bench campbell), and ROSS 2.3's run_campbell on the
# same rotor and speeds, in this one run; medians of repeats (BENCH_REPEATS, default 5 for
# rotorsim, 3 for ROSS), one BLAS thread, wall and CPU time, and the ratios.
# Creates bench/.venv-ross on first use (bench/setup_ross_venv.sh). Not part of .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x bench/.venv-ross/bin/python ] || bench/setup_ross_venv.sh
rs=$(cargo bench -q -p rotorsim --bench campbell 2>/dev/null | tail -1)
ross=$(OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 \
    bench/.venv-ross/bin/python bench/ross_campbell.py "${ROSS_REPEATS:-3}" 2>/dev/null | tail -1)
python3 - "$rs" "$ross" <<'PY'
import json, sys
a, b = json.loads(sys.argv[1]), json.loads(sys.argv[2])
out = {**a, **b}
for k in ("full_order", "modal_basis_40"):
    out[f"ratio_ross_over_{k}_wall"] = b["ross_run_campbell_median_wall_s"] / a[k]["median_wall_s"]
    out[f"ratio_ross_over_{k}_cpu"] = b["ross_run_campbell_median_cpu_s"] / a[k]["median_cpu_s"]
print(json.dumps(out, indent=2))
PY
