"""Type stubs of the native module `rotorsim._native` (Rust, pyo3). Use `import rotorsim`.

The docstrings are the first paragraphs of the Rust doc comments (the runtime `__doc__`),
which are their one source: tests/test_stub_docs.py fails when the two differ.
"""

from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

VERSION: str

class CaseError(ValueError):
    """A case that cannot be run: unknown or misspelt field, wrong type, value out of range. The
    message is the CLI's: the file, the field, the value and what is allowed."""

class SolverError(RuntimeError):
    """A run that ended as a fault (solver failure or wall-clock limit). The message is the outcome
    description of summary.json; `err.result` holds everything computed up to the last good
    state."""

    result: Any

class Interrupted(KeyboardInterrupt):
    """Ctrl-C during a run (a KeyboardInterrupt): the run stopped at its next step, and
    `err.result` holds what it computed up to there (a Result, or a list of them for run_many;
    None where a call has no partial result)."""

    result: Any
    raw: Any

class Case:
    """A validated rotorsim case (the TOML schema of `rotorsim case --print-default`)."""

    @staticmethod
    def default() -> "Case":
        """The built-in default case (the paper's Fig. 9, Table 1 data)."""
    @staticmethod
    def paper(name: str) -> "Case":
        """The built-in case `name`, any that `rotorsim run --paper-case` takes (see
        `rotorsim.paper_cases()`). A `-scaled` variant runs its no-rub case first (well under a
        second) and takes its clearance from that run's R_max, as the CLI does."""
    @staticmethod
    def from_toml(path: Union[str, "PathLike[str]"]) -> "Case":
        """Reads and validates the case file at `path` (TOML)."""
    @staticmethod
    def from_toml_text(text: str, source: str = "case text") -> "Case":
        """Parses and validates case-file text; `source` names it in messages."""
    def with_(self, **changes: Any) -> "Case":
        """A validated copy with dotted keys of the schema set, as `--set key=value` does:
        `case.with_(**{"stator.clearance_m": 1.5e-5, "solver.method": "dopri5"})`."""
    def to_toml(self) -> str:
        """The case as TOML, as the CLI writes it to `case.toml` (overrides included)."""
    @property
    def name(self) -> str:
        """The case name."""
    @property
    def source(self) -> str:
        """Where the case came from (file name, `built-in case ...`), as messages name it."""
    @property
    def warnings(self) -> List[str]:
        """Legal but suspicious choices in the case, in words (the CLI prints them as warnings)."""
    def __eq__(self, other: object) -> bool: ...

class FeCase:
    """A validated finite-element rotor case (`model = "finite-element"`; see examples/rotors/)."""

    @staticmethod
    def from_toml(path: Union[str, "PathLike[str]"]) -> "FeCase":
        """Reads and validates the finite-element case file at `path` (TOML)."""
    @staticmethod
    def from_toml_text(text: str, source: str = "case text") -> "FeCase":
        """Parses and validates finite-element case text; `source` names it in messages."""
    def with_(self, **changes: Any) -> "FeCase":
        """A validated copy with dotted keys set, as `--set key=value` (`disk[1].width_m`)."""
    def to_toml(self) -> str:
        """The case as TOML."""
    @property
    def name(self) -> str:
        """The case name."""
    @property
    def source(self) -> str:
        """Where the case came from, as messages name it."""

RawRun = Tuple[List[str], List[np.ndarray], str, Dict[str, Any]]

def builtin_case_names() -> List[Tuple[str, str]]:
    """Names and one-line descriptions of every built-in case, in the order of `rotorsim cases`: the
    paper's seven, `fig4-drive` and the `-scaled` variants."""

def run(case: Union[Case, FeCase], *, max_wall_s: Optional[float] = None) -> RawRun:
    """Runs `case`, a 4-DOF or a finite-element one (GIL released; Ctrl-C raises
    KeyboardInterrupt). Returns the column names, one numpy array per column, the summary as
    summary.json text and the contacts."""

def run_many(
    cases: Sequence[Union[Case, FeCase]],
    *,
    keep_series: bool = True,
    workers: Optional[int] = None,
    max_wall_s: Optional[float] = None,
) -> List[RawRun]:
    """Runs `cases` on `workers` threads (all cores when None), results in the order given;
    `keep_series=False` keeps only the summaries and contacts."""

def steady(
    case: Union[Case, FeCase],
    speed_rpm: float,
    *,
    discard_revs: float = 200.0,
    revs: float = 200.0,
    section_rad: float = 0.0,
    lyapunov: bool = False,
    probe_node: Optional[int] = None,
) -> Tuple[str, Dict[str, np.ndarray], "FileStudyHandle"]:
    """A constant-speed run of `case`, a 4-DOF or a finite-element one (as `rotorsim steady`),
    analysed at the probe at `probe_node` of a finite-element rotor (its first probe when None):
    returns the result as JSON text (summary, Poincare points, orders, classification, Lyapunov
    exponent) and a dict of arrays (the recorded samples t_s, x_m, y_m, psi_rad, and the full
    spectrum), and a handle whose `write(dir)` writes the CLI's files."""

def bifurcation(
    case: Union[Case, FeCase],
    param: str,
    values: Sequence[float],
    *,
    speed_rpm: float = 3000.0,
    discard_revs: float = 200.0,
    revs: float = 200.0,
    section_rad: float = 0.0,
    lyapunov: bool = False,
    continuation: bool = False,
    probe_node: Optional[int] = None,
) -> Tuple[str, "FileStudyHandle"]:
    """A bifurcation sweep of `case` over `param` (speed, clearance or friction), one steady run per
    value, in parallel (or, with `continuation`, in order from the previous final state). Returns
    the points as JSON text and a handle whose `write(dir)` writes the CLI's files. `case` is a 4-DOF or a finite-element one (analysed at the probe at
    `probe_node`, its first when None; its clearance and friction are its first stator's; no
    continuation)."""

def modes(case: FeCase, speed_rpm: float = 0.0) -> Tuple[str, Dict[str, np.ndarray], "FileStudyHandle"]:
    """The damped modes of `case` at `speed_rpm`: modes.json's content as JSON text (the same keys
    as `rotorsim modes` writes), a dict of per-mode arrays, and a handle whose `write(dir)` writes
    the CLI's files (the lowest 6 modes' shapes drawn)."""

class Sweep:
    """A checked sweep file: a base case and the keys to vary (grids, zipped groups, Monte Carlo
    draws), numbered runs from 0 as `rotorsim sweep` numbers them."""

    @staticmethod
    def from_toml(path: Union[str, "PathLike[str]"]) -> "Sweep":
        """Reads and checks the sweep file at `path` (a relative `base.case` is relative to it)."""
    @staticmethod
    def from_toml_text(text: str, path: Union[str, "PathLike[str]"] = "sweep text") -> "Sweep":
        """Checks sweep-file text; `path` names it in messages and anchors a relative `base.case`
        path (the current directory by default)."""
    def __len__(self) -> int: ...
    @property
    def columns(self) -> List[Tuple[str, str]]:
        """The table's columns as (name, kind), kind one of "int", "float", "text", "bool":
        `run_id`, the varied keys, `outcome`, `message`, then the summary's scalars."""
    @property
    def parameters(self) -> List[str]:
        """The varied keys, in column order."""
    @property
    def wall_clock_columns(self) -> List[str]:
        """Columns that measure the machine, not the physics (they differ between reruns)."""
    @property
    def hash(self) -> str:
        """The hash of the sweep file (and its base case file), as the CLI's manifest keeps it."""
    def values(self, run_id: int) -> List[Any]:
        """The varied values of run `run_id`, in parameter order (random draws depend on the seed
        and the run id only)."""
    def point(self, run_id: int) -> str:
        """Run `run_id` as a self-contained point (TOML text: its base case, overrides and values),
        for `run_point` in any process."""

def run_point(point: str) -> List[Any]:
    """Runs one point (the TOML of `Sweep.point`) and returns its row of the sweep table, cells in
    column order (None where the CLI's table is empty). A point that fails (an invalid case, a
    solver failure) is a row with its outcome; only text that is no point raises."""

def run_points(sweep: Sweep, run_ids: Sequence[int], *, workers: Optional[int] = None) -> List[List[Any]]:
    """Runs the points `run_ids` of `sweep` on `workers` threads (all cores when None), rows in the
    order given, as `rotorsim sweep` runs them."""

class CampbellStudyHandle:
    """A Campbell diagram (`rotorsim campbell`): `json()` is campbell.json's text, `write(dir)`
    writes the CLI's files (campbell.json, campbell.csv, the Campbell and stability plots)."""

    def json(self) -> str:
        """campbell.json's content as JSON text."""
    def write(self, dir: str) -> None:
        """Writes campbell.json, campbell.csv and the plots into `dir` (created if missing)."""

class UnbalanceStudyHandle:
    """An unbalance response (`rotorsim unbalance-response`): `json()` is
    unbalance_response.json's text, `write(dir)` writes the CLI's files."""

    def json(self) -> str:
        """unbalance_response.json's content as JSON text."""
    def write(self, dir: str) -> None:
        """Writes unbalance_response.json and .csv, the Bode plots and the peaks' shapes into
        `dir` (created if missing)."""

def campbell(
    case: Union[Case, FeCase],
    to_rpm: float,
    *,
    steps: int = 50,
    modes: Optional[int] = None,
    all_modes: bool = False,
    modal_basis: Optional[int] = None,
    stability_over_spectrum: bool = False,
    from_rpm: float = 0.0,
) -> CampbellStudyHandle:
    """The Campbell diagram of `case` (a 4-DOF or a finite-element one) from `from_rpm` to `to_rpm`, as
    `rotorsim campbell` computes it; a bad option raises ValueError with the CLI's message."""

def unbalance_response(
    case: Union[Case, FeCase],
    to_rpm: float,
    *,
    steps: int = 400,
    operating_rpm: Optional[Tuple[float, float]] = None,
    nodes: Optional[Sequence[int]] = None,
    from_rpm: float = 0.0,
) -> UnbalanceStudyHandle:
    """The steady unbalance response of `case` (a 4-DOF or a finite-element one) at `steps`
    speeds up to `to_rpm`, as `rotorsim unbalance-response` computes it; a bad option raises
    ValueError with the CLI's message."""

class FileStudyHandle:
    """A critical speed map (`rotorsim critical-speeds`) or a static deflection (`rotorsim
    static`): `json()` is its JSON file's text, `write(dir)` writes the CLI's files."""

    def json(self) -> str:
        """The JSON file's content as JSON text."""
    def write(self, dir: str) -> None:
        """Writes the CLI's files into `dir` (created if missing)."""

def critical_speeds(case: FeCase, *, count: int = 4) -> FileStudyHandle:
    """The undamped critical speed map of a finite-element `case` (as `rotorsim critical-speeds`),
    `count` critical speeds per stiffness, with the critical speeds at the bearings' own
    stiffness."""

def static_deflection(case: Union[Case, FeCase]) -> FileStudyHandle:
    """The static deflection under gravity of `case` (as `rotorsim static`): a finite-element
    rotor's with its bearings' reactions, the 4-DOF rotor's sag (M + m_u) g / k."""

class WaterfallHandle:
    """A start-up's waterfall (`rotorsim waterfall`): the spectra as numpy arrays (`arrays()`:
    `time_s`, `speed_rpm`, `frequency_hz` and `amplitude_m`, one row per window), the run's
    summary as JSON text (`json()`), and `write(dir)` for the CLI's files."""

    def json(self) -> str:
        """The run's summary and the waterfall's settings (case, probe, window_s) as JSON text."""
    def arrays(self) -> Dict[str, np.ndarray]:
        """The spectra: `time_s`, `speed_rpm` and `frequency_hz` (1-D) and `amplitude_m` (windows x
        frequencies), float64."""
    def write(self, dir: str) -> None:
        """Writes waterfall.csv and the waterfall's figures into `dir` (created if missing)."""

def waterfall(case: Union[Case, FeCase], *, probe_node: Optional[int] = None) -> WaterfallHandle:
    """The start-up waterfall of `case` (a 4-DOF or a finite-element one, at the probe at
    `probe_node`, its first when None), as `rotorsim waterfall`: full spectra over 0.5 s windows
    against speed. A run that stops before one window raises SolverError."""

def load(path: Union[str, "PathLike[str]"]) -> Union[Case, FeCase]:
    """Reads and validates the case file at `path` of either model, chosen by its `model` key as
    every command reads it: a `rotorsim.FeCase` for `model = "finite-element"`, a
    `rotorsim.Case` otherwise."""

def four_dof_modes(case: Case, speed_rpm: float = 0.0) -> Tuple[str, Dict[str, np.ndarray], "FileStudyHandle"]:
    """The modes of the paper's 4-DOF rotor `case` at `speed_rpm`, linearised about steady
    rotation (as `rotorsim modes --paper-case ...`): modes.json's content as JSON text, a dict
    of per-mode arrays, and a handle whose `write(dir)` writes the CLI's files."""
