#!/usr/bin/env bash
# Creates bench/.venv-ross with ROSS (ross-rotordynamics) for the peer benchmark.
# plotly is pinned below 6: ROSS 2.3.0 does not import with plotly 6 or later.
set -euo pipefail
cd "$(dirname "$0")"
python3 -m venv .venv-ross
.venv-ross/bin/pip install --quiet --upgrade pip
.venv-ross/bin/pip install --quiet -r requirements-ross.txt
echo "venv ready: bench/.venv-ross"
