#!/usr/bin/env bash
# Regenerates ross_reference.json and ross_element.json from ROSS 2.3.0, in the bench's ROSS venv
# (bench/.venv-ross, created by bench/setup_ross_venv.sh on first use). Takes a few minutes.
# ROSS's import prints a REFPROP/CoolProp warning on stdout; it is harmless here.
set -euo pipefail
cd "$(dirname "$0")/../.."
[ -x bench/.venv-ross/bin/python ] || bench/setup_ross_venv.sh
bench/.venv-ross/bin/python validation/fe_rotors/ross_modes.py "$@"
