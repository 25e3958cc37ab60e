#!/usr/bin/env bash
# Cost of the finite-element start-up against the mesh: the two-disk example rotor on 6, 12,
# 24 and 48 equal elements (disks at 1/3 and 2/3 of the span, bearings at the ends), a 20 s
# ramp to 10 000 rpm with 1 ms output, without rub and with the light rub of
# examples/rotors/two-disk-rub.toml at the first disk. Prints one line per run: elements,
# case, steps, contacts, outcome, user CPU time of the whole `rotorsim run` (median of
# REPEATS runs).
#
#   bench/fe_scaling.sh [BINARY] [REPEATS]      (default target/release/rotorsim, 3)
set -euo pipefail
bin=${1:-target/release/rotorsim}
repeats=${2:-3}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for n in ${MESHES:-6 12 24 48}; do
  a=$((n / 3)); b=$((2 * n / 3))
  for kind in norub rub; do
    src=examples/rotors/two-disk.toml
    [ "$kind" = rub ] && src=examples/rotors/two-disk-rub.toml
    # Through markers, so that a renumbered node is not renumbered again.
    sed -e "s/^elements = 12/elements = $n/" \
        -e "s/^node = 4\$/node = @a/" -e "s/^node = 8\$/node = @b/" -e "s/^node = 12\$/node = @n/" \
        -e "s/@a/$a/; s/@b/$b/; s/@n/$n/" "$src" > "$dir/case-$n-$kind.toml"
    walls=()
    for r in $(seq "$repeats"); do
      /usr/bin/time -f %U -o "$dir/cpu" "$bin" run "$dir/case-$n-$kind.toml" -q --force -o "$dir/out-$n-$kind" > /dev/null
      walls+=("$(cat "$dir/cpu")")
    done
    python3 - "$n" "$kind" "$dir/out-$n-$kind/summary.json" "${walls[@]}" <<'PY'
import json, statistics, sys
n, kind, path, *walls = sys.argv[1:]
s = json.load(open(path))
print(f"{n:>3} elements {kind:>6}: steps {s['solver']['steps']:>7}, contacts {s.get('contact_count', 0):>5}, "
      f"outcome {s['outcome']}, CPU (user) median {statistics.median(map(float, walls)):.2f} s of {[round(float(w), 3) for w in walls]}")
PY
  done
done
