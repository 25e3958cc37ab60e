"""Type stubs of the native module `rotorsim._native` (Rust, pyo3). Use `import rotorsim`."""

from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

VERSION: str

class CaseError(ValueError):
    """A case that cannot be run; the message is the CLI's (file, field, value, what is allowed)."""

class SolverError(RuntimeError):
    """A run that ended as a fault (solver failure, wall-clock limit); ``result`` holds the partial result."""

    result: Any

class Case:
    """A validated rotorsim case (the TOML schema of ``rotorsim case --print-default``); immutable."""

    @staticmethod
    def default() -> "Case":
        """The built-in default case (the paper's Fig. 9, Table 1 data)."""
    @staticmethod
    def paper(name: str) -> "Case":
        """The paper's built-in case ``name`` (see ``rotorsim.paper_cases()``)."""
    @staticmethod
    def from_toml(path: Union[str, "PathLike[str]"]) -> "Case":
        """Reads and validates the case file at ``path`` (TOML)."""
    @staticmethod
    def from_toml_text(text: str, source: str = "case text") -> "Case":
        """Parses and validates case-file text; ``source`` names it in messages."""
    def with_(self, **changes: Any) -> "Case":
        """A validated copy with dotted keys set, as ``--set key=value``:
        ``case.with_(**{"stator.clearance_m": 1.5e-5})``."""
    def to_toml(self) -> str:
        """The case as TOML, as the CLI writes ``case.toml``."""
    @property
    def name(self) -> str:
        """The case name."""
    @property
    def source(self) -> str:
        """Where the case came from, as messages name it."""
    @property
    def warnings(self) -> List[str]:
        """Legal but suspicious choices in the case, in words."""
    def __eq__(self, other: object) -> bool: ...

class FeCase:
    """A validated finite-element rotor case (``model = "finite-element"``); immutable."""

    @staticmethod
    def from_toml(path: Union[str, "PathLike[str]"]) -> "FeCase":
        """Reads and validates the finite-element case file at ``path`` (TOML)."""
    @staticmethod
    def from_toml_text(text: str, source: str = "case text") -> "FeCase":
        """Parses and validates finite-element case text."""
    def with_(self, **changes: Any) -> "FeCase":
        """A validated copy with dotted keys set, as ``--set`` (``disk[1].width_m``)."""
    def to_toml(self) -> str:
        """The case as TOML."""
    @property
    def name(self) -> str:
        """The case name."""
    @property
    def source(self) -> str:
        """Where the case came from."""

RawRun = Tuple[List[str], List[np.ndarray], str, Dict[str, Any]]

def paper_case_names() -> List[Tuple[str, str]]:
    """Names and one-line descriptions of the paper's built-in cases."""

def run(case: Case, *, max_wall_s: Optional[float] = None) -> RawRun:
    """Runs ``case``: (column names, one array per column, summary.json text, contacts)."""

def run_many(
    cases: Sequence[Case],
    *,
    keep_series: bool = True,
    workers: Optional[int] = None,
    max_wall_s: Optional[float] = None,
) -> List[RawRun]:
    """Runs ``cases`` in parallel, results in order (series empty without ``keep_series``)."""

def steady(
    case: Case,
    speed_rpm: float,
    *,
    discard_revs: float = 200.0,
    revs: float = 200.0,
    section_rad: float = 0.0,
    lyapunov: bool = False,
) -> Tuple[str, Dict[str, np.ndarray]]:
    """A constant-speed run: (steady.json text, arrays of the record and the full spectrum)."""

def bifurcation(
    case: Case,
    param: str,
    values: Sequence[float],
    *,
    speed_rpm: float = 3000.0,
    discard_revs: float = 200.0,
    revs: float = 200.0,
    section_rad: float = 0.0,
    lyapunov: bool = False,
    continuation: bool = False,
) -> str:
    """A bifurcation sweep over ``param``: bifurcation.json's points as JSON text."""

def modes(case: FeCase, speed_rpm: float = 0.0) -> Tuple[str, Dict[str, np.ndarray]]:
    """Damped modes at ``speed_rpm``: (modes.json text, per-mode arrays)."""

class Sweep:
    """A checked sweep file (the schema of ``rotorsim sweep``): runs numbered from 0."""

    @staticmethod
    def from_toml(path: Union[str, "PathLike[str]"]) -> "Sweep":
        """Reads and checks the sweep file at ``path`` (a relative ``base.case`` is relative to it)."""
    @staticmethod
    def from_toml_text(text: str, path: Union[str, "PathLike[str]"] = "sweep text") -> "Sweep":
        """Checks sweep-file text; ``path`` names it and anchors a relative ``base.case``."""
    def __len__(self) -> int: ...
    @property
    def columns(self) -> List[Tuple[str, str]]:
        """The table's columns as (name, kind), kind one of "int", "float", "text", "bool"."""
    @property
    def parameters(self) -> List[str]:
        """The varied keys, in column order."""
    @property
    def wall_clock_columns(self) -> List[str]:
        """Columns that measure the machine, not the physics."""
    @property
    def hash(self) -> str:
        """The hash of the sweep file and its base case file."""
    def values(self, run_id: int) -> List[Any]:
        """The varied values of run ``run_id``."""
    def point(self, run_id: int) -> str:
        """Run ``run_id`` as self-contained TOML text, for ``run_point`` in any process."""

def run_point(point: str) -> List[Any]:
    """Runs one point (``Sweep.point``): its row of the sweep table, cells in column order."""

def run_points(sweep: Sweep, run_ids: Sequence[int], *, workers: Optional[int] = None) -> List[List[Any]]:
    """Runs points of ``sweep`` on ``workers`` threads, rows in the order of ``run_ids``."""
