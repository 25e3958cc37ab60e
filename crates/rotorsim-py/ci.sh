#!/usr/bin/env bash
# Builds the `rotorsim` wheel with maturin in a fresh venv, installs it and runs the pytest
# suite (which compares against the release CLI). Needs python3 (3.9+) with venv and pip, a
# Rust toolchain, and PyPI for maturin, numpy, pandas, pytest and dask[distributed] (the sweep
# tests run a real two-process Dask LocalCluster). Run from anywhere.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
venv="$here/.venv-ci"
started=$(date +%s)
# Each step's wall time, printed at the end (which part of the job takes the time).
last=$started; steps=""
step() { local now; now=$(date +%s); steps="$steps $1 $(( now - last )) s;"; last=$now; }
python3 -m venv --clear "$venv"
# shellcheck disable=SC1091
. "$venv/bin/activate"
python -m pip install -q --upgrade pip
python -m pip install -q "maturin>=1.7,<2" numpy pandas pytest "dask[distributed]"
step "venv and packages"
# The crate is not a default member: lint it here, with the same packages as .ci/run's clippy
# (the same features, so after .ci/run this is a no-op).
(cd "$root" && cargo clippy --workspace --exclude ode-peers --all-targets --release -q -- -D warnings)
step clippy
# The CLI the tests compare against (already built by .ci/run: then a no-op).
(cd "$root" && cargo build --release -q -p rotorsim-cli)
step CLI
rm -rf "$here/dist"
(cd "$here" && maturin build --release --quiet --out dist)
python -m pip install -q --force-reinstall --no-deps "$here"/dist/rotorsim-*.whl
step wheel
# Run from the tests folder, so `import rotorsim` is the installed wheel, not the source tree.
cd "$here/tests"
# ROTORSIM_REQUIRE_DASK: the Dask test fails, rather than skips, without dask installed.
ROTORSIM_REQUIRE_DASK=1 ROTORSIM_CLI="$root/target/release/rotorsim" python -m pytest -q -p no:cacheprovider .
step tests
echo "rotorsim-py: wheel built, installed and tested in $(( $(date +%s) - started )) s:$steps"
