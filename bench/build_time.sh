#!/usr/bin/env bash
# The edit-compile cost of a library change: after touching fe/transient/equations.rs, the
# wall time of `cargo test --release --no-run` (the library and every test executable built
# and linked), median of REPEATS, in the checkout CHECKOUT (default: this one) with its target
# directory already built (warm cache). Run on an idle machine (load below 1).
#
#   bench/build_time.sh [CHECKOUT] [REPEATS]
set -euo pipefail
dir=${1:-$(dirname "$0")/..}; repeats=${2:-3}
cd "$dir"
cargo test --release --no-run -q 2>/dev/null
times=()
for r in $(seq "$repeats"); do
  touch crates/rotorsim/src/fe/transient/equations.rs
  start=$(date +%s.%N)
  cargo test --release --no-run -q 2>/dev/null
  end=$(date +%s.%N)
  times+=("$(python3 -c "print(f'{$end - $start:.1f}')")")
done
echo "$(git rev-parse --short HEAD): cargo test --release --no-run after touching equations.rs: ${times[*]} s; median $(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (repeats + 1) / 2 ))p") s (load $(cut -d' ' -f1 /proc/loadavg) at the end)"
