#!/usr/bin/env bash
# Damped modes of the 50-element rotor (validation/fe_rotors/fifty_elements.toml, 255 DOFs) at
# 10 000 rpm: rotorsim's fe::modes against ROSS 2.3's run_modal (dense, shapes of the lowest
# 16 modes, one BLAS thread), both timed in this one run, medians of repeats, and the ratio.
# Creates bench/.venv-ross on first use (bench/setup_ross_venv.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x bench/.venv-ross/bin/python ] || bench/setup_ross_venv.sh
rs=$(cargo bench -q -p rotorsim --bench fe_modes 2>/dev/null | tail -1)
ross=$(OPENBLAS_NUM_THREADS=1 bench/.venv-ross/bin/python - <<'PY' 2>/dev/null | tail -1
import json, sys
sys.path.insert(0, "validation/fe_rotors")
import ross_modes
_, t = ross_modes.timing(7)
print(json.dumps({"ross_run_modal_median_s": t["dense"]["median_s"], "ross_default_sparse_median_s": t["ross_default"]["median_s"]}))
PY
)
python3 - "$rs" "$ross" <<'PY'
import json, sys
a, b = json.loads(sys.argv[1]), json.loads(sys.argv[2])
r = a["rotorsim_modes_50_elements_median_s"]
print(json.dumps({**a, **b, "ratio_ross_dense_over_rotorsim": b["ross_run_modal_median_s"] / r,
                  "ratio_ross_default_over_rotorsim": b["ross_default_sparse_median_s"] / r}, indent=2))
PY
