#!/usr/bin/env bash
# The three walkthroughs a newcomer does from the README, on a fresh build, each ending in a
# check of a number: a finite-element sweep run as two shards and merged, a steady run of a
# finite-element rotor with rub, and a Campbell diagram from Python.
#
# Usage: tools/walkthroughs.sh [PYTHON]   (PYTHON: an interpreter with the rotorsim wheel
# installed; default crates/rotorsim-py/.venv-ci/bin/python, which crates/rotorsim-py/ci.sh
# leaves). Run from anywhere; writes into target/walkthroughs/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
python="${1:-$root/crates/rotorsim-py/.venv-ci/bin/python}"
cargo build --release -q -p rotorsim-cli
bin="$root/target/release/rotorsim"
out="$root/target/walkthroughs"
rm -rf "$out"
mkdir -p "$out"

echo "1. a finite-element sweep as two shards, merged"
"$bin" sweep examples/sweeps/fe-clearance.toml --shard 1/2 -q -o "$out/shard-1"
"$bin" sweep examples/sweeps/fe-clearance.toml --shard 2/2 -q -o "$out/shard-2"
"$bin" merge "$out/shard-1" "$out/shard-2" -o "$out/sweep"
python3 - "$out/sweep/sweep.csv" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 6, f"{len(rows)} rows, expected the 3 x 2 grid"
assert [int(r["run_id"]) for r in rows] == list(range(6)), "rows in run order"
assert all(r["outcome"] == "completed" for r in rows), [r["outcome"] for r in rows]
for r in rows:
    clearance, r_max = float(r["stator[0].clearance_m"]), float(r["r_max_m"])
    # The deepest penetration is how far R_max passes the row's clearance (0 short of it).
    assert abs(float(r["max_penetration_m"]) - max(0.0, r_max - clearance)) < 1e-12, r
    assert (int(r["contact_count"]) > 0) == (r_max > clearance), r
touched = sum(int(r["contact_count"]) > 0 for r in rows)
print(f"   6 rows in order, {touched} reaching their stator; each deepest penetration is R_max - clearance")
EOF

echo "2. a steady run of a finite-element rotor with rub"
"$bin" steady examples/rotors/jeffcott-fe-rub.toml --speed-rpm 1663 --discard-revs 100 --revs 50 \
    -o "$out/steady" > "$out/steady.txt"
python3 - "$out/steady/steady.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["probe"] == "node4", d["probe"]
assert d["contact_pattern"] != "no-contact" and d["record_contacts"] > 0, d["contact_pattern"]
assert d["summary"]["max_penetration_m"] > 0
assert d["orders"][0][0] == 1.0 and d["orders"][0][1] > 0
print(f"   {d['record_contacts']} contacts in the record ({d['contact_pattern']}), 1X {d['orders'][0][1]:.3e} m")
EOF

echo "3. a Campbell diagram from Python"
"$python" - "$out/campbell" "$bin" <<'EOF'
import json, pathlib, subprocess, sys
import rotorsim
out, cli = pathlib.Path(sys.argv[1]), sys.argv[2]
case = rotorsim.FeCase.from_toml("examples/rotors/two-disk.toml")
c = rotorsim.campbell(case, 6000)
c.write(out)
assert (out / "campbell.png").exists() and (out / "campbell.csv").exists()
# The first forward 1X crossing lies near the undamped critical speed at the bearings'
# stiffness (the bearings' damping moves it by well under 1 %).
forward = [x["speed_rpm"] for x in c.critical_speeds if x["harmonic"] == 1 and x["whirl"] == "forward"]
undamped = [p["speed_rpm"] for p in rotorsim.critical_speeds(case).data["map"]["at_bearing_stiffness"] if p["whirl"] == "forward"]
assert abs(forward[0] - undamped[0]) < 0.01 * undamped[0], (forward, undamped)
# The same diagram as the CLI's.
subprocess.run([cli, "campbell", "examples/rotors/two-disk.toml", "--to-rpm", "6000", "-o", str(out / "cli")], check=True, capture_output=True)
cli_json = json.loads((out / "cli" / "campbell.json").read_text())
assert cli_json["campbell"]["critical_speeds"] == c.critical_speeds
print(f"   first forward 1X critical {forward[0]:.1f} rpm (undamped at the bearings' stiffness {undamped[0]:.1f} rpm), as the CLI's")
EOF
echo "walkthroughs: all three passed"
