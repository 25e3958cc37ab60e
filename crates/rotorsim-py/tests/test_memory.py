"""No per-call leak: resident memory grows less than 5 MB over 1000 analysis calls (after a
warm-up that fills the allocator's pools and Python's caches)."""

import gc
import os

import rotorsim
from conftest import ROOT

TWO_DISK = ROOT / "examples" / "rotors" / "two-disk.toml"


def resident_bytes():
    with open(f"/proc/{os.getpid()}/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_a_thousand_analysis_calls_do_not_grow_resident_memory():
    fe = rotorsim.FeCase.from_toml(TWO_DISK)
    paper = rotorsim.Case.paper("fig9-torsion-stiff-rub").with_(**{"solver.end_time_s": 0.01})
    calls = [
        lambda: rotorsim.modes(fe, 3000),
        lambda: rotorsim.unbalance_response(fe, 3000, steps=4),
        lambda: rotorsim.campbell(paper, 3000, steps=2),
        lambda: rotorsim.run(paper),
    ]
    for _ in range(50):
        for call in calls:
            call()
    gc.collect()
    before = resident_bytes()
    for _ in range(250):
        for call in calls:
            call()
    gc.collect()
    grown = resident_bytes() - before
    assert grown < 5 * 2**20, f"resident memory grew {grown / 2**20:.2f} MB over 1000 calls"
