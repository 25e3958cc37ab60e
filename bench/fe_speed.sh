#!/usr/bin/env bash
# The finite-element start-up's cost, two binaries side by side in one run: the two-disk
# example (12 elements) 20 s ramp to 10 000 rpm without rub and with the light rub of
# two-disk-rub.toml, and the compressor example (a speed-table bearing), 1 ms output, DOP853
# at the case files' rtol (1e-6) unless overridden (CASES="two-disk" runs a subset).
# User CPU time of `rotorsim run` (median of REPEATS), interleaved so that both binaries see
# the same machine load. Further arguments are overrides for both (solver.rtol=1e-9).
#
#   bench/fe_speed.sh OLD_BINARY NEW_BINARY [REPEATS] [KEY=VALUE ...]
set -euo pipefail
old=$1; new=$2; repeats=${3:-3}
shift $(( $# < 3 ? $# : 3 ))
sets=()
for kv in "$@"; do sets+=(--set "$kv"); done
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for case in ${CASES:-two-disk two-disk-rub compressor}; do
  declare -A cpu=()
  for r in $(seq "$repeats"); do
    for b in old new; do
      bin=$old; [ $b = new ] && bin=$new
      /usr/bin/time -f %U -o "$dir/cpu" "$bin" run "examples/rotors/$case.toml" -q --force -o "$dir/out-$b" ${sets[@]+"${sets[@]}"} > /dev/null
      cpu[$b]="${cpu[$b]:-} $(cat "$dir/cpu")"
    done
  done
  for b in old new; do
    python3 - "$case" "$b" "$dir/out-$b/summary.json" ${cpu[$b]} <<'PY'
import json, statistics, sys
case, b, path, *cpu = sys.argv[1:]
s = json.load(open(path))
print(f"{case:>13} {b}: steps {s['solver']['steps']}, rhs {s['solver']['rhs_calls']}, outcome {s['outcome']}, "
      f"contacts {s.get('contact_count', 0)}, CPU median {statistics.median(map(float, cpu)):.2f} s of {cpu}")
PY
  done
  unset cpu
done
