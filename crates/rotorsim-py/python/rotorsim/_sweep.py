"""Sweep files from Python, on this machine's cores or on any ``concurrent.futures.Executor``.

The library expands the sweep (run ids, grid values, Monte Carlo draws that depend on the seed
and the run id only), each point travels to the executor as TOML text (its base case, overrides
and values: plain data, so a worker needs neither the sweep file nor its base case file), and
comes back as its row, plain Python values in the order of ``Sweep.columns``. The table is the
one ``rotorsim sweep`` writes to ``sweep.csv``: the same columns, one row per run in run-id
order, failed points as rows with their outcome.
"""

from __future__ import annotations

import os
from concurrent.futures import Executor
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import Sweep


def run_point(point: str) -> List[Any]:
    """Runs one sweep point, the TOML text of :meth:`Sweep.point`, and returns its row: the
    cells in the order of :attr:`Sweep.columns`, None where ``sweep.csv`` is empty.

    This is what an executor's workers run; it is a plain module-level function, so process
    pools and Dask pickle it by reference (the workers need ``rotorsim`` installed).
    """
    return _native.run_point(point)


def _column(kind: str, cells: List[Any]) -> Any:
    """One typed column: int64 (float64 with NaN when a cell is empty), float64 with NaN for
    empty cells, bool, or a list of str (as pandas reads sweep.parquet)."""
    if kind in ("int", "float"):
        if kind == "int" and all(c is not None for c in cells):
            return np.asarray(cells, dtype=np.int64)
        return np.asarray([np.nan if c is None else c for c in cells], dtype=np.float64)
    if kind == "bool" and all(c is not None for c in cells):
        return np.asarray(cells, dtype=bool)
    return list(cells)


def table_of(sweep: Sweep, rows: Sequence[Sequence[Any]], as_pandas: Optional[bool] = None) -> Any:
    """The sweep table of ``rows`` (each as :func:`run_point` returns it): a pandas DataFrame
    when pandas is installed (``as_pandas=None``) or asked for, else a dict of columns."""
    columns = sweep.columns
    table: Dict[str, Any] = {name: _column(kind, [r[j] for r in rows]) for j, (name, kind) in enumerate(columns)}
    if as_pandas is False:
        return table
    try:
        import pandas as pd
    except ImportError:
        if as_pandas:
            raise
        return table
    return pd.DataFrame(table)


def _on_executor(executor: Executor, sweep: Sweep, run_ids: List[int]) -> List[List[Any]]:
    futures = [executor.submit(run_point, sweep.point(i)) for i in run_ids]
    try:
        return [f.result() for f in futures]
    except BaseException:
        for f in futures:
            f.cancel()
        raise


def run_sweep(
    sweep: Sweep,
    executor: Optional[Executor] = None,
    *,
    workers: Optional[int] = None,
    run_ids: Optional[Sequence[int]] = None,
    as_pandas: Optional[bool] = None,
) -> Any:
    """Runs the points of ``sweep`` (all, or ``run_ids``) and returns their table, rows in
    run-id order. Without ``executor`` the points run here on ``workers`` threads (all cores
    when None), as ``rotorsim sweep -j workers``; with one, each point is submitted to it."""
    if not isinstance(sweep, Sweep):
        raise TypeError(f"expected a rotorsim.Sweep, got {type(sweep).__name__}")
    ids = sorted({int(i) for i in run_ids}) if run_ids is not None else list(range(len(sweep)))
    if executor is None:
        rows = _native.run_points(sweep, ids, workers=workers)
    else:
        if not isinstance(executor, Executor):
            raise TypeError(
                f"executor: expected a concurrent.futures.Executor (a process pool, "
                f"a Dask client's get_executor()), got {type(executor).__name__}"
            )
        if workers is not None:
            raise ValueError("workers: the executor decides how many points run at once; pass one or the other")
        rows = _on_executor(executor, sweep, ids)
    for i, row in zip(ids, rows):
        if row[0] != i:
            raise RuntimeError(f"the executor returned the row of run {row[0]} for run {i}")
    return table_of(sweep, rows, as_pandas)


def sweep_file(
    path: Union[str, "os.PathLike[str]"],
    executor: Optional[Executor] = None,
    *,
    workers: Optional[int] = None,
    as_pandas: Optional[bool] = None,
) -> Any:
    """Runs the sweep file at ``path`` (the schema of ``rotorsim sweep``) and returns its
    table, as :func:`rotorsim.sweep` does for ``Sweep.from_toml(path)``."""
    return run_sweep(Sweep.from_toml(path), executor, workers=workers, as_pandas=as_pandas)


__all__: Tuple[str, ...] = ("Sweep", "run_point", "run_sweep", "sweep_file", "table_of")
