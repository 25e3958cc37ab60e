#!/usr/bin/env bash
# Creates bench/.venv with numpy and scipy for the peer benchmarks.
set -euo pipefail
cd "$(dirname "$0")"
python3 -m venv .venv
.venv/bin/pip install --quiet --upgrade pip
.venv/bin/pip install --quiet -r requirements.txt
echo "venv ready: bench/.venv"
