#!/usr/bin/env bash
# Independent check of rotorsim against a Python model of the paper solved with scipy.
# Creates validation/.venv on first use, runs rotorsim on the no-rub cases fig5, fig8, fig10
# (rtol 1e-10; R(t) on the 1 ms grid compared over 20 s) and the rub cases fig6, fig9, fig11
# (rtol 1e-12; first contact time, the first 10 contact onsets and releases, and R(t) up to
# the 10th release compared, contact changes located as events in both codes), then writes
# OUT_DIR/python_comparison.json: {"rows": [{check, against, tolerance, measured}, ...]}.
# paper_model.py exits non-zero if solve_ivp fails or stops short.
# Usage: validation/run.sh [OUT_DIR] (default out/validation).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
out="${1:-$root/out/validation}"
if [ ! -x "$here/.venv/bin/python" ]; then
  python3 -m venv "$here/.venv"
  "$here/.venv/bin/pip" install --quiet -r "$here/requirements.txt"
fi
mkdir -p "$out"
rm -f "$out/python_comparison.json"
cargo build --release --quiet --manifest-path "$root/Cargo.toml"
run() { # case rtol
  "$root/target/release/rotorsim" run --quiet --force --paper-case "$1" \
    --set solver.rtol="$2" -o "$out/$1"
}
for case in fig5-lateral fig8-torsion-stiff fig10-cross-coupled; do
  run "$case" 1e-10
done
for case in fig6-lateral-rub fig9-torsion-stiff-rub fig11-cross-coupled-rub; do
  run "$case" 1e-12
done
"$here/.venv/bin/python" "$here/paper_model.py" "$out"
