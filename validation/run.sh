#!/usr/bin/env bash
# Independent check of rotorsim against a Python model of the paper solved with scipy.
# Creates validation/.venv on first use, runs rotorsim on fig5, fig8 and fig10, and compares
# R(t) on the 1 ms grid. Usage: validation/run.sh [OUT_DIR] (default out/validation).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
out="${1:-$root/out/validation}"
if [ ! -x "$here/.venv/bin/python" ]; then
  python3 -m venv "$here/.venv"
  "$here/.venv/bin/pip" install --quiet -r "$here/requirements.txt"
fi
mkdir -p "$out"
cargo build --release --quiet --manifest-path "$root/Cargo.toml"
for case in fig5-lateral fig8-torsion-stiff fig10-cross-coupled; do
  "$root/target/release/rotorsim" run --quiet --force --paper-case "$case" \
    --set solver.rtol=1e-10 -o "$out/$case"
done
"$here/.venv/bin/python" "$here/paper_model.py" "$out"
