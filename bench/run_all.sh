#!/usr/bin/env bash
# Reproduces every table of BENCHMARKS.md: rotorsim's own benchmarks, then the peer
# comparisons with scipy and ROSS (each in its own venv, created on first use).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release
cargo bench -p ode --bench jeffcott_rub
cargo bench -p rotorsim --bench rotor
# ode DOP853 against the Rust peers: the Jeffcott rub, the 100-state chain, fig8.
cargo run --release -p ode-peers -- all 9 out/ode-peers
for i in 1 2 3 4 5; do /usr/bin/time -f "paper: %e s wall, %M KB" ./target/release/rotorsim paper -o /tmp/rotorsim-paper-bench; done
for j in 1 2; do rm -rf /tmp/sweep-bench-$j; /usr/bin/time -f "sweep -j $j: %e s wall, %U s user" ./target/release/rotorsim sweep examples/sweeps/bench-1000.toml -o /tmp/sweep-bench-$j -j $j -q; done
[ -x bench/.venv/bin/python ] || bench/setup_venv.sh
bench/.venv/bin/python bench/scipy_jeffcott.py 5
bench/.venv/bin/python bench/scipy_paper.py 3
[ -x bench/.venv-ross/bin/python ] || bench/setup_ross_venv.sh
bench/.venv-ross/bin/python bench/ross_jeffcott.py 1.0
# The finite-element run-up against ROSS's time response (exits 1 while a check fails: the
# 100x target is not met yet, see BENCHMARKS.md), and Dask's overhead per sweep point.
bench/fe_transient_vs_ross.sh || echo "fe_transient_vs_ross: a check did not hold (see the report above)"
[ -x crates/rotorsim-py/.venv-ci/bin/python ] || bash crates/rotorsim-py/ci.sh
crates/rotorsim-py/.venv-ci/bin/python bench/sweep_dask_overhead.py --repeats 5
