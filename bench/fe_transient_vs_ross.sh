#!/usr/bin/env bash
# The finite-element start-up at prescribed speed against ROSS 2.3's time response (issue 15):
# a run-up of examples/rotors/two-disk.toml (disks' unbalance in phase) from 0 to 1500 rpm in
# 3 s, through the first critical speed (about 96 rad/s). ROSS's Newmark step is halved from 2 ms
# until its R_max changes by under 1e-3; at that step ROSS is timed (median of 3) against
# `rotorsim run` of the same case and ramp (median of 3), in this one run. Checks R_max per disk
# within 1% and rotorsim at least 100x faster per simulated second; exit 0 when both hold.
# Options are passed on (see bench/fe_transient_vs_ross.py --help). Not part of .ci/run: about
# 2 minutes on an idle machine. Creates bench/.venv-ross on first use.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x bench/.venv-ross/bin/python ] || bench/setup_ross_venv.sh
cargo build --release -q -p rotorsim-cli
OPENBLAS_NUM_THREADS=1 bench/.venv-ross/bin/python bench/fe_transient_vs_ross.py "$@" 2>/dev/null \
  | sed -n '/^{/,$p'
