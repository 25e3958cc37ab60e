"""rotorsim from Python: start-up transients of an unbalanced rotor with rotor-to-stator rub.

The simulator is rotorsim's Rust library (the same code as the ``rotorsim`` command); this
package hands its results over as numpy float64 arrays and plain dicts.

>>> import rotorsim
>>> case = rotorsim.Case.paper("fig9-torsion-stiff-rub")
>>> result = rotorsim.run(case)
>>> result.summary["r_max_m"]          # the keys and values of summary.json
>>> result.x, result.y                 # numpy float64 arrays on the 1 ms output grid
>>> rotorsim.sweep(case, {"stator.clearance_m": [1.5e-5, 1.7e-5, 1.9e-5]})
>>> rotorsim.sweep_file("examples/sweeps/clearance-friction.toml")   # as `rotorsim sweep`
>>> rotorsim.sweep(rotorsim.Sweep.from_toml("study.toml"), client.get_executor())  # on Dask

Finite-element rotors (``model = "finite-element"``, see examples/rotors/) load as
:class:`FeCase`; :func:`modes` gives their damped modes at a speed.

Errors: a bad case raises :class:`CaseError` with the CLI's message; a run that ends as a
fault (solver failure, wall-clock limit) raises :class:`SolverError`, whose ``result`` holds
what was computed. Ctrl-C interrupts a long call with ``KeyboardInterrupt``. Long calls
release the GIL.
"""

from __future__ import annotations

import json
from concurrent.futures import Executor
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _native
from ._native import Case, CaseError, FeCase, Interrupted, SolverError, Sweep, load
from ._results import (
    BifurcationResult,
    CampbellResult,
    ModesResult,
    Result,
    SteadyResult,
    StudyResult,
    UnbalanceResult,
    WaterfallResult,
)
from ._sweep import run_point, run_sweep, sweep_file

__version__: str = _native.VERSION

__all__ = [
    "Case",
    "FeCase",
    "Interrupted",
    "load",
    "Sweep",
    "CaseError",
    "SolverError",
    "Result",
    "SteadyResult",
    "BifurcationResult",
    "ModesResult",
    "CampbellResult",
    "UnbalanceResult",
    "campbell",
    "unbalance_response",
    "critical_speeds",
    "static_deflection",
    "bearing",
    "StudyResult",
    "WaterfallResult",
    "waterfall",
    "paper_cases",
    "run",
    "run_many",
    "sweep",
    "sweep_file",
    "run_point",
    "steady",
    "bifurcation",
    "modes",
]

#: Outcomes that are faults (the CLI's exit status 1): :func:`run` raises SolverError for them.
FAILURE_OUTCOMES = ("solver-failure", "wall-clock-limit")


def paper_cases() -> Dict[str, str]:
    """Every built-in case, as ``rotorsim cases`` lists them: name -> one-line description.

    The paper's seven cases, ``fig4-drive`` and the ``-scaled`` variants (clearance from a
    run of their no-rub case), in figure order; each name is one :meth:`Case.paper` and the
    CLI's ``--paper-case`` take.
    """
    return dict(_native.builtin_case_names())


def _as_case(case: Optional[Case]) -> Case:
    if case is None:
        return Case.default()
    if not isinstance(case, Case):
        raise TypeError(f"expected a rotorsim.Case, got {type(case).__name__}")
    return case


def _as_runnable(case: Union[Case, FeCase, None]) -> Union[Case, FeCase]:
    """A case of either model for a transient run (the default case when None)."""
    if case is None:
        return Case.default()
    if not isinstance(case, (Case, FeCase)):
        raise TypeError(f"expected a rotorsim.Case or rotorsim.FeCase, got {type(case).__name__}")
    return case


def _result(case: Case, raw: Any) -> Result:
    names, arrays, summary_json, contacts = raw
    return Result(case, dict(zip(names, arrays)), json.loads(summary_json), contacts)


def _check(result: Result) -> Result:
    if result.summary["outcome"] in FAILURE_OUTCOMES:
        err = SolverError(result.summary["outcome_description"])
        err.result = result  # type: ignore[attr-defined]
        raise err
    return result


def run(case: Union[Case, FeCase, None] = None, *, max_wall_s: Optional[float] = None, check: bool = True) -> Result:
    """Runs ``case`` (the default case, the paper's Fig. 9, when None) and returns its Result.

    ``case`` is a :class:`Case` (the paper's 4-DOF rotor) or a :class:`FeCase` (a
    finite-element rotor: its start-up, as ``rotorsim run`` integrates it, with the same
    columns and summary keys as its timeseries.csv and summary.json).

    ``max_wall_s`` stops the run (outcome ``wall-clock-limit``) after that much wall time.
    With ``check`` (the default) an outcome that is a fault raises :class:`SolverError`
    carrying the outcome description and, as ``err.result``, the partial result; the stop
    rules (runaway, dry whip) are outcomes, not errors. Ctrl-C raises KeyboardInterrupt.
    """
    case = _as_runnable(case)
    try:
        raw = _native.run(case, max_wall_s=max_wall_s)
    except Interrupted as err:
        partial = getattr(err, "raw", None)
        err.result = None if partial is None else _result(case, partial)  # type: ignore[attr-defined]
        raise
    result = _result(case, raw)
    return _check(result) if check else result


def run_many(
    cases: Sequence[Union[Case, FeCase]],
    *,
    workers: Optional[int] = None,
    max_wall_s: Optional[float] = None,
    check: bool = False,
) -> List[Result]:
    """Runs ``cases`` in parallel on ``workers`` threads (all cores when None).

    The results come back in the order of ``cases``, each identical to a single :func:`run`.
    With ``check`` the first result whose outcome is a fault raises :class:`SolverError`.
    """
    cases = [_as_runnable(c) for c in cases]
    try:
        raws = _native.run_many(cases, keep_series=True, workers=workers, max_wall_s=max_wall_s)
    except Interrupted as err:
        partial = getattr(err, "raw", None)
        err.result = None if partial is None else [_result(c, r) for c, r in zip(cases, partial)]  # type: ignore[attr-defined]
        raise
    results = [_result(c, r) for c, r in zip(cases, raws)]
    if check:
        for r in results:
            _check(r)
    return results


def _values(v: Any) -> List[Any]:
    """A list of plain Python values (numpy arrays and scalars converted)."""
    if hasattr(v, "tolist"):
        v = v.tolist()
    return [x.item() if hasattr(x, "item") else x for x in v]


def _variations(variations: Union[Mapping[str, Sequence[Any]], Sequence[Mapping[str, Any]]]) -> List[Dict[str, Any]]:
    if isinstance(variations, Mapping):
        keys = list(variations)
        columns = [_values(variations[k]) for k in keys]
        lengths = {len(c) for c in columns}
        if len(lengths) > 1:
            sizes = ", ".join(f"{k}: {len(c)}" for k, c in zip(keys, columns))
            raise ValueError(f"sweep: every key needs as many values ({sizes})")
        n = lengths.pop() if lengths else 0
        return [{k: c[i] for k, c in zip(keys, columns)} for i in range(n)]
    return [dict(v) for v in variations]


def _flatten(d: Mapping[str, Any], prefix: str = "") -> Dict[str, Any]:
    out: Dict[str, Any] = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, Mapping):
            out.update(_flatten(v, key + "."))
        elif not isinstance(v, list):
            out[key] = v
    return out


def sweep(
    base: Union[Case, FeCase, Sweep],
    variations: Union[Mapping[str, Sequence[Any]], Sequence[Mapping[str, Any]], Executor, None] = None,
    *,
    executor: Optional[Executor] = None,
    workers: Optional[int] = None,
    max_wall_s: Optional[float] = None,
    as_pandas: Optional[bool] = None,
) -> Any:
    """Runs a sweep and returns one row per run, in order.

    **A sweep file** (``base`` a :class:`Sweep`, ``Sweep.from_toml(path)``): every run of the
    file, as ``rotorsim sweep``, into the table of its ``sweep.csv`` (the same columns: ``run_id``,
    the varied keys, ``outcome``, ``message``, the summary's scalars; failed points are rows with
    their outcome). ``executor`` (also the second argument) is any
    ``concurrent.futures.Executor``: a ``ProcessPoolExecutor``, or a Dask cluster's
    ``distributed.Client(...).get_executor()``; each point is sent to it as TOML text and comes
    back as plain values. Without one the points run here on ``workers`` threads (all cores when
    None). ``max_wall_s`` is the file's ``[sweep] max_wall_s``.

    **Variations of a case** (``base`` a :class:`Case` or an :class:`FeCase`, whose array
    entries take their index: ``"stator[0].clearance_m"``): ``variations`` maps dotted case keys to
    equally long lists of values, taken together
    (``{"stator.clearance_m": [1.5e-5, 1.7e-5], "stator.friction_coefficient": [0.1, 0.2]}``
    is two runs), or is a list of dicts of changes, one per run. Each variation is validated
    first (a bad key raises :class:`CaseError` before anything runs). They run on ``workers``
    threads here.

    The rows hold the variation's values, then every scalar of the run's summary (nested ones
    as ``energy.motor_work_j``, ``solver.steps``, ...; a missing value as NaN). Runs that end
    as a fault are rows like any other (see the ``outcome`` column). Returns a pandas
    DataFrame when pandas is installed (``as_pandas=None``) or asked for, else a dict of
    arrays (numbers as numpy arrays, text as lists).
    """
    if isinstance(base, Sweep):
        if isinstance(variations, Executor):
            if executor is not None:
                raise TypeError("sweep: the executor is given twice")
            executor, variations = variations, None
        if variations is not None:
            raise TypeError("sweep: a Sweep names its own parameters; the second argument is an executor")
        if max_wall_s is not None:
            raise ValueError("max_wall_s: a sweep file sets it as [sweep] max_wall_s")
        return run_sweep(base, executor, workers=workers, as_pandas=as_pandas)
    if executor is not None or isinstance(variations, Executor):
        raise TypeError("sweep: an executor runs the points of a sweep file (a rotorsim.Sweep), not variations of a Case")
    if variations is None:
        raise TypeError("sweep: variations of the case are missing")
    base = _as_runnable(base)
    changes = _variations(variations)
    cases = [base.with_(**c) for c in changes]
    try:
        raws = _native.run_many(cases, keep_series=False, workers=workers, max_wall_s=max_wall_s)
    except Interrupted as err:
        err.result = None  # type: ignore[attr-defined]
        raise
    rows = []
    for c, raw in zip(changes, raws):
        row = dict(c)
        row.update(_flatten(json.loads(raw[2])))
        rows.append(row)
    keys: List[str] = []
    for r in rows:
        keys.extend(k for k in r if k not in keys)
    table: Dict[str, Any] = {}
    for k in keys:
        values = [r.get(k) for r in rows]
        if all(isinstance(v, str) for v in values):
            table[k] = values
        elif all(isinstance(v, bool) for v in values):
            table[k] = np.asarray(values, dtype=bool)
        elif all(isinstance(v, int) and not isinstance(v, bool) for v in values):
            table[k] = np.asarray(values, dtype=np.int64)
        elif all(v is None or isinstance(v, (int, float)) for v in values):
            table[k] = np.asarray([np.nan if v is None else v for v in values], dtype=np.float64)
        else:
            table[k] = values
    if as_pandas is False:
        return table
    try:
        import pandas as pd
    except ImportError:
        if as_pandas:
            raise
        return table
    return pd.DataFrame(table)


def steady(
    case: Union[Case, FeCase, None],
    speed_rpm: float,
    *,
    discard_revs: float = 200.0,
    revs: float = 200.0,
    section_rad: float = 0.0,
    lyapunov: bool = False,
    probe_node: Optional[int] = None,
) -> SteadyResult:
    """A constant-speed run of ``case`` at ``speed_rpm``, as ``rotorsim steady``.

    ``discard_revs`` revolutions are discarded as transient and ``revs`` recorded, with a
    Poincare section where the rotor angle passes ``section_rad``; ``lyapunov`` adds the
    largest Lyapunov exponent (Benettin's method; the 4-DOF rotor only). A :class:`FeCase` is
    analysed at the probe at ``probe_node`` (its first probe when None). Returns a
    :class:`SteadyResult`.
    """
    text, arrays, handle = _native.steady(
        _as_runnable(case),
        float(speed_rpm),
        discard_revs=float(discard_revs),
        revs=float(revs),
        section_rad=float(section_rad),
        lyapunov=lyapunov,
        probe_node=probe_node,
    )
    return SteadyResult(json.loads(text), arrays, handle)


def bifurcation(
    case: Union[Case, FeCase, None],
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
) -> BifurcationResult:
    """A bifurcation sweep, as ``rotorsim bifurcation``: one steady run per value of ``param``.

    ``param`` is ``"speed"`` (rpm; ``speed_rpm`` is then unused), ``"clearance"`` (m) or
    ``"friction"`` (coefficient) at ``speed_rpm``. The points run in parallel, or with
    ``continuation`` one after another, each from the previous point's final state (run it
    up and down to see hysteresis; the 4-DOF rotor only). A :class:`FeCase` is analysed at the
    probe at ``probe_node`` (its first when None), its clearance and friction its first
    stator's. Returns a :class:`BifurcationResult`.
    """
    values = [float(v) for v in values]
    text, handle = _native.bifurcation(
        _as_runnable(case),
        param,
        values,
        speed_rpm=float(speed_rpm),
        discard_revs=float(discard_revs),
        revs=float(revs),
        section_rad=float(section_rad),
        lyapunov=lyapunov,
        continuation=continuation,
        probe_node=probe_node,
    )
    return BifurcationResult(param, json.loads(text), handle)


def modes(case: Union[Case, FeCase], speed_rpm: float = 0.0) -> ModesResult:
    """The damped modes of ``case`` at ``speed_rpm``, as ``rotorsim modes``: a
    :class:`ModesResult` whose ``data`` is modes.json's content (a finite-element rotor's with
    node shapes; the 4-DOF rotor's linearised about steady rotation, without)."""
    if isinstance(case, Case):
        text, arrays, handle = _native.four_dof_modes(case, float(speed_rpm))
        return ModesResult(json.loads(text), arrays, handle)
    if not isinstance(case, FeCase):
        raise TypeError(f"expected a rotorsim.Case or rotorsim.FeCase, got {type(case).__name__}")
    text, arrays, handle = _native.modes(case, float(speed_rpm))
    return ModesResult(json.loads(text), arrays, handle)


def campbell(
    case: Union[Case, FeCase, None],
    to_rpm: float,
    *,
    steps: int = 50,
    modes: Optional[int] = None,
    all_modes: bool = False,
    modal_basis: Optional[int] = None,
    stability_over_spectrum: bool = False,
    from_rpm: float = 0.0,
) -> CampbellResult:
    """The Campbell diagram of ``case`` (a :class:`Case` or :class:`FeCase`) from ``from_rpm``
    to ``to_rpm`` in ``steps`` intervals, as ``rotorsim campbell`` computes it (the same options,
    checks and messages: a bad value raises ValueError). ``modes`` tracked (default 8, or every
    mode of a smaller rotor). Returns a :class:`CampbellResult`; its ``write(dir)`` writes the
    CLI's files.
    """
    return CampbellResult(
        _native.campbell(
            _as_runnable(case),
            float(to_rpm),
            steps=int(steps),
            modes=modes,
            all_modes=all_modes,
            modal_basis=modal_basis,
            stability_over_spectrum=stability_over_spectrum,
            from_rpm=float(from_rpm),
        )
    )


def unbalance_response(
    case: Union[Case, FeCase, None],
    to_rpm: float,
    *,
    steps: int = 400,
    operating_rpm: Optional[Sequence[float]] = None,
    nodes: Optional[Sequence[int]] = None,
    from_rpm: float = 0.0,
) -> UnbalanceResult:
    """The steady unbalance response of ``case`` (a :class:`Case` or :class:`FeCase`) over
    ``steps`` speed intervals from ``from_rpm`` to ``to_rpm`` (the speed 0 left out), as ``rotorsim unbalance-response`` computes it:
    amplitudes and phases at ``nodes`` (default the disks' nodes; the 4-DOF rotor's station 0),
    peaks with amplification factors and, with ``operating_rpm = (A, B)``, separation margins.
    Returns an :class:`UnbalanceResult`; its ``write(dir)`` writes the CLI's files.
    """
    operating = None if operating_rpm is None else (float(operating_rpm[0]), float(operating_rpm[1]))
    return UnbalanceResult(
        _native.unbalance_response(
            _as_runnable(case),
            float(to_rpm),
            steps=int(steps),
            operating_rpm=operating,
            nodes=None if nodes is None else [int(n) for n in nodes],
            from_rpm=float(from_rpm),
        )
    )


def critical_speeds(case: FeCase, *, count: int = 4) -> StudyResult:
    """The undamped critical speed map of a finite-element ``case``, as ``rotorsim
    critical-speeds``: ``count`` critical speeds per bearing stiffness from 1e5 to 1e10 N/m, and
    (``data["map"]["at_bearing_stiffness"]``) the critical speeds at the bearings' own direct
    stiffness. Returns a :class:`StudyResult`; its ``write(dir)`` writes the CLI's files.
    """
    return StudyResult(_native.critical_speeds(case, count=int(count)))


def static_deflection(case: Union[Case, FeCase]) -> StudyResult:
    """The static deflection under gravity of ``case``, as ``rotorsim static``: a finite-element
    rotor's with its bearings' reactions, the 4-DOF rotor's sag (M + m_u) g / k (carried by
    its shaft stiffness). Returns a :class:`StudyResult` (``data["static"]``); its
    ``write(dir)`` writes the CLI's files.
    """
    return StudyResult(_native.static_deflection(case))


def bearing(case: FeCase, node: int, speeds_rpm) -> StudyResult:
    """A fluid-film bearing of ``case`` alone, as ``rotorsim bearing``: at each of
    ``speeds_rpm`` its equilibrium (eccentricity ratio, attitude angle, minimum film, Sommerfeld
    number) and its eight coefficients, in ROSS's axes (x horizontal, y up, the load in -y).
    Returns a :class:`StudyResult` (``data["points"]``); its ``write(dir)`` writes
    bearing.json and the figures.
    """
    return StudyResult(_native.bearing(case, int(node), [float(s) for s in speeds_rpm]))


def waterfall(case: Union[Case, FeCase, None] = None, *, probe_node: Optional[int] = None) -> WaterfallResult:
    """The start-up waterfall of ``case`` (a :class:`Case` or :class:`FeCase`), as ``rotorsim
    waterfall``: full spectra of X + iY over 0.5 s windows against speed, at the probe at
    ``probe_node`` of a finite-element rotor (its first when None). Returns a
    :class:`WaterfallResult`; its ``write(dir)`` writes the CLI's files.
    """
    return WaterfallResult(_native.waterfall(_as_runnable(case), probe_node=probe_node))
