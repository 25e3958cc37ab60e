#!/usr/bin/env bash
# fig8's 20 s start-up (rtol 1e-9, DOP853, records discarded): solver time of two builds of
# the `case_run` bench side by side in one run. Each round runs OLD with rows formed, NEW with
# rows formed and NEW with a sink that keeps no rows (a sweep's, BENCH_ROWS=0), each the median
# of 5 solves in one process. This shared machine switches between speeds every few seconds,
# so the three are interleaved and each ratio is taken within its round; it prints the
# medians of the times and the median and quartiles of the per-round ratios. Build a binary
# with `cargo bench -p rotorsim --bench case_run --no-run` (the path is printed as
# "Executable ..."), the old one in a worktree of the old commit. With OLD_NO_ROWS=1 (an old
# build that knows BENCH_ROWS) each round also runs OLD without rows, and the no-rows ratio is
# old to new without rows; else it is the old with rows to the new without.
#
#   [OLD_NO_ROWS=1] bench/fig8_speed.sh OLD_CASE_RUN NEW_CASE_RUN [ROUNDS] [CASE]
set -euo pipefail
old=$1; new=$2; rounds=${3:-21}; case=${4:-fig8-torsion-stiff}
once() { BENCH_CASE=$case BENCH_REPEATS=5 "$@" | sed -n 's/.*median \([0-9.]*\) ms.*/\1/p'; }
for r in $(seq "$rounds"); do
  line="$(once "$old") $(once "$new") $(BENCH_ROWS=0 once "$new")"
  [ "${OLD_NO_ROWS:-0}" = 1 ] && line="$line $(BENCH_ROWS=0 once "$old")"
  echo "$line"
done | python3 -c '
import statistics as st, sys
rows = [list(map(float, l.split())) for l in sys.stdin]
o, n, z = (st.median(c) for c in list(zip(*rows))[:3])
print(f"{len(rows)} rounds, medians: old {o:.2f} ms, new {n:.2f} ms, new without rows {z:.2f} ms")
if len(rows[0]) == 4:
    print(f"old without rows {st.median(x[3] for x in rows):.2f} ms")
for name, j in (("with rows", 1), ("without rows", 2)):
    r = sorted((x[3] if j == 2 and len(x) == 4 else x[0]) / x[j] for x in rows)
    q = len(r) // 4
    print(f"old / new {name}: median {st.median(r):.3f}, quartiles {r[q]:.3f}-{r[-1 - q]:.3f}")'
