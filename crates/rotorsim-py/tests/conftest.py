"""Shared helpers: the repository root and the `rotorsim` command to compare against."""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]

#: Summary fields that measure wall-clock time, and so differ between any two runs.
WALL_CLOCK_FIELDS = ("wall_time_s",)


@pytest.fixture(scope="session")
def cli() -> Path:
    """The release `rotorsim` binary: $ROTORSIM_CLI (then it must exist) or target/release."""
    given = os.environ.get("ROTORSIM_CLI")
    path = Path(given) if given else ROOT / "target" / "release" / "rotorsim"
    if not path.exists():
        if given:
            pytest.fail(f"ROTORSIM_CLI={given} does not exist")
        pytest.skip("no target/release/rotorsim: run `cargo build --release` (ci.sh does)")
    return path


def run_cli(cli: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Runs the CLI with `args`, returning the completed process (text output)."""
    p = subprocess.run([str(cli), *args], capture_output=True, text=True, timeout=300)
    if check and p.returncode != 0:
        raise AssertionError(f"rotorsim {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def cli_summary(cli: Path, out: Path, *args: str) -> dict:
    """summary.json of `rotorsim run args -o out`."""
    run_cli(cli, "run", "--quiet", "--force", "-o", str(out), *args)
    return json.loads((out / "summary.json").read_text())


def without_wall_clock(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in WALL_CLOCK_FIELDS}
