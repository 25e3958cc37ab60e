#!/usr/bin/env python3
"""Issue 21's must-not-change check: compare the seven paper cases' summary.json of two runs.

Usage: tools/compare_summaries.py BEFORE_DIR AFTER_DIR
(each holding one folder per paper case, as written by `rotorsim run --paper-case NAME -o DIR/NAME`).

No-rub cases: every number of the summary within 1e-9 relative (the energy residual against the
vibration energy scale), solver step counts and events reported. Rub cases: the first contact time
within 1e-9 relative and the same outcome. Also reports the largest relative difference of the
time series columns and whether the files are bit-identical. Exits 1 on a violation.
"""
import csv
import json
import math
import pathlib
import sys

NO_RUB = ["fig5-lateral", "fig7-torsion-tuned", "fig8-torsion-stiff", "fig10-cross-coupled"]
RUB = ["fig6-lateral-rub", "fig9-torsion-stiff-rub", "fig11-cross-coupled-rub"]
SKIP = {"wall_time_s", "version", "outcome_description"}
TOL = 1e-9


def flat(obj, prefix=""):
    if isinstance(obj, dict):
        for k, v in obj.items():
            if k not in SKIP:
                yield from flat(v, f"{prefix}{k}.")
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from flat(v, f"{prefix}{i}.")
    else:
        yield prefix.rstrip("."), obj


def rel(a, b, scale=None):
    s = scale if scale is not None else max(abs(a), abs(b))
    return 0.0 if a == b else abs(a - b) / s if s > 0 else math.inf


def series_diff(a, b):
    with open(a) as fa, open(b) as fb:
        ra, rb = list(csv.reader(fa)), list(csv.reader(fb))
    if len(ra) != len(rb):
        return math.inf
    cols = list(zip(*[[float(x) for x in r] for r in ra[1:]]))
    colsb = list(zip(*[[float(x) for x in r] for r in rb[1:]]))
    worst = 0.0
    for ca, cb in zip(cols, colsb):
        scale = max(max(abs(x) for x in ca), 1e-300)
        worst = max(worst, max(abs(x - y) for x, y in zip(ca, cb)) / scale)
    return worst


def main():
    before, after = map(pathlib.Path, sys.argv[1:3])
    bad = False
    for case in NO_RUB + RUB:
        sa = json.loads((before / case / "summary.json").read_text())
        sb = json.loads((after / case / "summary.json").read_text())
        fa, fb = dict(flat(sa)), dict(flat(sb))
        identical = all(fa[k] == fb.get(k) for k in fa if not k.startswith("solver"))
        ts = series_diff(before / case / "timeseries.csv", after / case / "timeseries.csv")
        line = f"{case:26s} outcome {sa['outcome']:>10s}/{sb['outcome']:<10s}"
        if case in NO_RUB:
            worst, where = 0.0, ""
            vib = sa["energy"]["vibration_scale_j"]
            for k, va in fa.items():
                vb = fb.get(k)
                if isinstance(va, (int, float)) and not isinstance(va, bool) and not k.startswith("solver"):
                    r = rel(va, vb, vib if k == "energy.residual_j" else None)
                    if r > worst:
                        worst, where = r, k
                elif va != vb and not k.startswith("solver"):
                    worst, where = math.inf, k
            ok = worst <= TOL and sa["outcome"] == sb["outcome"]
            line += f" worst summary rel diff {worst:.2e} ({where or '-'})"
        else:
            fa_t, fb_t = sa["first_contact_time_s"], sb["first_contact_time_s"]
            r = 0.0 if fa_t == fb_t else (rel(fa_t, fb_t) if fa_t and fb_t else math.inf)
            ok = r <= TOL and sa["outcome"] == sb["outcome"]
            line += f" first contact {fa_t} rel diff {r:.2e}; contacts {sa['contact_count']}/{sb['contact_count']}"
        line += f"; steps {sa['solver']['steps']}/{sb['solver']['steps']}"
        line += f"; events {sa['solver']['events']}/{sb['solver']['events']}"
        line += f"; series rel diff {ts:.1e}; {'bit-identical' if identical else 'differs'}"
        line += "" if ok else "  <-- VIOLATION"
        bad |= not ok
        print(line)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
