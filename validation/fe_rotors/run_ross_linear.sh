#!/usr/bin/env bash
# Regenerates ross_linear.json (Campbell frequencies, unbalance response, run_campbell timing)
# from ROSS 2.3.0 in the bench's ROSS venv (bench/.venv-ross, made by bench/setup_ross_venv.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
[ -x bench/.venv-ross/bin/python ] || bench/setup_ross_venv.sh
bench/.venv-ross/bin/python validation/fe_rotors/ross_linear.py "$@"
