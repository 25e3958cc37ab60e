"""The result types of rotorsim's runs and analyses: numpy arrays and plain dicts."""

from __future__ import annotations

import json
import os
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Union

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    import pandas

    from ._native import Case

Array = np.ndarray


class Result:
    """A transient run: the recorded time series, the contacts and the summary.

    Attributes:
        case: the case that was run.
        columns: every recorded column by name, on the output grid (``t_s``, ``theta_rad``,
            ``speed_rpm``, ``psi_rad``, ``psi_dot_rad_s``, ``x_m``, ``y_m``, ``x_dot_m_s``,
            ``y_dot_m_s``, ``r_m``, ``in_contact`` (bool), ``normal_force_n``,
            ``motor_torque_nm``, ``friction_torque_nm``), each a 1-D numpy array of one length;
            everything but the flag is float64, in the SI units the names say.
        summary: summary.json as a dict: the same keys and values.
        contacts: one entry per contact (onset to release), as columns: ``start_s``,
            ``end_s``, ``speed_rpm``, ``max_penetration_m``, ``max_normal_force_n`` (float64
            arrays), ``whirl`` (list of "forward"/"backward"), ``stator`` (int64 array).
    """

    def __init__(self, case: "Case", columns: Dict[str, Array], summary: Dict[str, Any], contacts: Dict[str, Any]):
        self.case = case
        self.columns = columns
        self.summary = summary
        self.contacts = contacts

    def __getitem__(self, name: str) -> Array:
        """The recorded column ``name`` (see :attr:`columns`)."""
        return self.columns[name]

    def __len__(self) -> int:
        return len(self.columns.get("t_s", ()))

    def __repr__(self) -> str:
        s = self.summary
        return f"<rotorsim.Result {s['case']!r}: {s['outcome']} at t = {s['stop_time_s']:.4f} s, {len(self)} samples, {s['contact_count']} contacts>"

    @property
    def outcome(self) -> str:
        """How the run ended: completed, runaway, dry-whip, solver-failure, wall-clock-limit, interrupted."""
        return str(self.summary["outcome"])

    @property
    def t(self) -> Array:
        """Time (s)."""
        return self.columns["t_s"]

    def _probe(self, quantity: str, unit: str) -> Array:
        """The 4-DOF column ``<quantity>_<unit>``, or a finite-element run's first probe's
        ``<quantity>_node<N>_<unit>``."""
        name = f"{quantity}_{unit}"
        if name in self.columns:
            return self.columns[name]
        for key in self.columns:
            if key.startswith(f"{quantity}_node") and key.endswith(f"_{unit}"):
                return self.columns[key]
        raise KeyError(name)

    @property
    def x(self) -> Array:
        """Lateral deflection X (m); a finite-element run's first probe's (``x_node<N>_m``)."""
        return self._probe("x", "m")

    @property
    def y(self) -> Array:
        """Lateral deflection Y (m); a finite-element run's first probe's."""
        return self._probe("y", "m")

    @property
    def r(self) -> Array:
        """Radial deflection R = sqrt(X^2 + Y^2) (m); a finite-element run's first probe's."""
        return self._probe("r", "m")

    @property
    def speed_rpm(self) -> Array:
        """Rotor speed (rpm)."""
        return self.columns["speed_rpm"]

    @property
    def psi(self) -> Array:
        """Torsional deflection psi (rad); zero throughout for the lateral model; a
        finite-element run's first probe's (``psi_node<N>_rad``)."""
        return self._probe("psi", "rad")

    @property
    def in_contact(self) -> Array:
        """Whether the rub contact is closed (bool); for a finite-element run, whether any
        stator's is (each stator's is ``in_contact_stator<K>_node<N>``)."""
        if "in_contact" in self.columns:
            return self.columns["in_contact"]
        flags = [v for k, v in self.columns.items() if k.startswith("in_contact_stator")]
        if not flags:
            raise KeyError("in_contact")
        return np.logical_or.reduce(flags)

    def to_pandas(self, what: str = "timeseries") -> "pandas.DataFrame":
        """The time series (``what="timeseries"``, one column per recorded column, as
        timeseries.csv) or the contacts (``what="contacts"``, as contacts.csv) as a DataFrame.
        Needs pandas."""
        import pandas as pd

        if what == "timeseries":
            return pd.DataFrame(self.columns)
        if what == "contacts":
            return pd.DataFrame(self.contacts)
        raise ValueError(f"what = {what!r}: must be 'timeseries' or 'contacts'")


class SteadyResult:
    """A constant-speed run (``rotorsim steady``): the record, its Poincare section, full
    spectrum, order amplitudes, classification and optionally the largest Lyapunov exponent.

    Attributes:
        data: the analysis as a dict (steady.json's keys: ``speed_rpm``, ``rotation_hz``,
            ``record_start_s``, ``poincare``, ``orders``, ``response``, ``whirl``,
            ``contact_pattern``, ``record_contacts``, ``lyapunov``, ``summary``).
        arrays: the recorded part: ``t_s``, ``x_m``, ``y_m``, ``psi_rad``, ``speed_rpm``, and
            the full spectrum of X + iY: ``spectrum_frequency_hz`` (negative: backward
            whirl), ``spectrum_amplitude_m``; float64 arrays.
    """

    def __init__(self, data: Dict[str, Any], arrays: Dict[str, Array], handle: Any = None):
        self.data = data
        self.arrays = arrays
        self._handle = handle
        points: List[Dict[str, Any]] = data["poincare"]
        keys = ("t_s", "x_m", "y_m", "x_dot_m_s", "y_dot_m_s", "psi_rad")
        self.poincare: Dict[str, Array] = {k: np.asarray([p[k] for p in points], dtype=np.float64) for k in keys}
        self.poincare["in_contact"] = np.asarray([p["in_contact"] for p in points], dtype=bool)

    def __repr__(self) -> str:
        return f"<rotorsim.SteadyResult {self.summary['case']!r} at {self.speed_rpm} rpm: {self.response_label}>"

    def write(self, directory: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the CLI's files into ``directory``: steady.json, poincare.csv,
        full_spectrum.csv and the figures."""
        self._handle.write(str(directory))

    @property
    def summary(self) -> Dict[str, Any]:
        """The run's summary (summary.json's keys)."""
        return self.data["summary"]

    @property
    def speed_rpm(self) -> float:
        """Rotor speed (rpm)."""
        return float(self.data["speed_rpm"])

    @property
    def t(self) -> Array:
        """Time of the recorded part (s)."""
        return self.arrays["t_s"]

    @property
    def x(self) -> Array:
        """X over the recorded part (m)."""
        return self.arrays["x_m"]

    @property
    def y(self) -> Array:
        """Y over the recorded part (m)."""
        return self.arrays["y_m"]

    @property
    def spectrum(self) -> "tuple[Array, Array]":
        """The full spectrum of X + iY: (frequency in Hz, amplitude in m)."""
        return self.arrays["spectrum_frequency_hz"], self.arrays["spectrum_amplitude_m"]

    @property
    def orders(self) -> Array:
        """Forward-whirl amplitudes of the orders 1X, 2X, 3X, 1/2X, 1/3X: rows (order, m)."""
        return np.asarray(self.data["orders"], dtype=np.float64).reshape(-1, 2)

    @property
    def response(self) -> Dict[str, Any]:
        """The classification from the Poincare set (``{"kind": "periodic", "n": 1}`` or ``{"kind": "aperiodic"}``)."""
        return self.data["response"]

    @property
    def response_label(self) -> str:
        """The classification in words, e.g. ``period-1``."""
        r = self.data["response"]
        return f"period-{r['n']}" if r.get("kind") == "periodic" else str(r.get("kind"))

    @property
    def lyapunov(self) -> Optional[Dict[str, Any]]:
        """``{"exponent": 1/s, "verdict": ..., "history": [[t, estimate], ...]}`` or None."""
        return self.data.get("lyapunov")


class BifurcationResult:
    """A bifurcation sweep (``rotorsim bifurcation``): one steady run per parameter value.

    Attributes:
        parameter: ``speed`` (rpm), ``clearance`` (m) or ``friction``.
        points: one dict per value (bifurcation.json's points): ``value``, ``response``,
            ``outcome``, ``section`` ([[X, Y], ...] at the Poincare section, m),
            ``contacts``, ``lyapunov_1_s``.
    """

    def __init__(self, parameter: str, points: List[Dict[str, Any]], handle: Any = None):
        self.parameter = parameter
        self.points = points
        self._handle = handle

    def write(self, directory: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the CLI's files into ``directory``: bifurcation.csv, bifurcation.json and the
        diagram."""
        self._handle.write(str(directory))

    def __len__(self) -> int:
        return len(self.points)

    def __repr__(self) -> str:
        return f"<rotorsim.BifurcationResult over {self.parameter}: {len(self)} points>"

    @property
    def values(self) -> Array:
        """The parameter values, in order (float64)."""
        return np.asarray([p["value"] for p in self.points], dtype=np.float64)

    @property
    def responses(self) -> List[str]:
        """The classification of each point (``period-1``, ``aperiodic``, ...)."""
        return [p["response"] for p in self.points]

    @property
    def sections(self) -> List[Array]:
        """Each point's Poincare samples as an (n, 2) float64 array of (X, Y) in m."""
        return [np.asarray(p["section"], dtype=np.float64).reshape(-1, 2) for p in self.points]

    @property
    def lyapunov(self) -> Array:
        """Each point's largest Lyapunov exponent (1/s), NaN where not computed."""
        return np.asarray([np.nan if p["lyapunov_1_s"] is None else p["lyapunov_1_s"] for p in self.points], dtype=np.float64)

    def diagram(self) -> Dict[str, Union[Array, List[str]]]:
        """The diagram's points (as bifurcation.csv): ``parameter``, ``x_m``, ``y_m`` arrays
        with one entry per Poincare sample, and ``response``, ``outcome`` lists."""
        rows = [(p["value"], x, y, p["response"], p["outcome"]) for p in self.points for x, y in p["section"]]
        return {
            "parameter": np.asarray([r[0] for r in rows], dtype=np.float64),
            "x_m": np.asarray([r[1] for r in rows], dtype=np.float64),
            "y_m": np.asarray([r[2] for r in rows], dtype=np.float64),
            "response": [r[3] for r in rows],
            "outcome": [r[4] for r in rows],
        }

    def to_pandas(self) -> "pandas.DataFrame":
        """:meth:`diagram` as a DataFrame. Needs pandas."""
        import pandas as pd

        return pd.DataFrame(self.diagram())


class ModesResult:
    """The damped modes of a finite-element rotor at one speed (``rotorsim modes``).

    Attributes:
        data: modes.json's content: ``case``, ``speed_rpm``, ``speed_rad_s``, ``dofs``,
            ``nodes``, ``modes`` (one dict per mode, sorted by natural frequency: eigenvalue,
            frequencies, damping ratio, log decrement, whirl, kind, shape per node),
            ``rigid_body_modes``, ``version``.
        arrays: per mode, float64: ``natural_frequency_rad_s``, ``damped_frequency_rad_s``,
            ``damping_ratio``, ``log_decrement`` (NaN for an overdamped mode).
    """

    def __init__(self, data: Dict[str, Any], arrays: Dict[str, Array], handle: Any = None):
        self.data = data
        self.arrays = arrays
        self._handle = handle

    def write(self, directory: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the CLI's files into ``directory``: modes.json, modes.csv and, for a
        finite-element rotor, the lowest six modes' shape figures."""
        self._handle.write(str(directory))

    def __len__(self) -> int:
        return len(self.data["modes"])

    def __repr__(self) -> str:
        return f"<rotorsim.ModesResult {self.data['case']!r} at {self.data['speed_rpm']} rpm: {len(self)} modes>"

    @property
    def natural_frequency_rad_s(self) -> Array:
        """|lambda| of each mode (rad/s), ascending."""
        return self.arrays["natural_frequency_rad_s"]

    @property
    def damped_frequency_rad_s(self) -> Array:
        """Im lambda of each mode (rad/s)."""
        return self.arrays["damped_frequency_rad_s"]

    @property
    def damping_ratio(self) -> Array:
        """-Re lambda / |lambda| of each mode."""
        return self.arrays["damping_ratio"]

    @property
    def whirl(self) -> List[str]:
        """Each mode's precession: forward, backward, mixed or none."""
        return [m["whirl"] for m in self.data["modes"]]

    @property
    def kind(self) -> List[str]:
        """Each mode's kind: lateral or torsional."""
        return [m["kind"] for m in self.data["modes"]]

    def shape(self, k: int) -> Dict[str, Array]:
        """Mode ``k``'s shape along the shaft: ``position_m`` and complex amplitudes ``x``,
        ``y``, ``alpha``, ``beta``, ``torsion`` (complex128), one entry per node."""
        nodes = self.data["modes"][k]["shape"]
        out: Dict[str, Array] = {"position_m": np.asarray([n["position_m"] for n in nodes], dtype=np.float64)}
        for c in ("x", "y", "alpha", "beta", "torsion"):
            out[c] = np.asarray([complex(*n[c]) for n in nodes], dtype=np.complex128)
        return out

    def to_pandas(self) -> "pandas.DataFrame":
        """One row per mode (as modes.csv). Needs pandas."""
        import pandas as pd

        return pd.DataFrame({**self.arrays, "whirl": self.whirl, "kind": self.kind})


class CampbellResult:
    """A Campbell diagram (``rotorsim campbell``): damped natural frequencies against speed,
    tracked modes, critical speeds (1X and 2X crossings) and the onset of instability.

    Attributes:
        data: campbell.json's content: ``case``, ``dofs``, ``to_rpm``, ``steps``, ``campbell``
            (``speeds_rad_s``, ``tracks`` with their points, ``critical_speeds``,
            ``onset_of_instability_rpm``, ...), ``wall_time_s``, ``version``.
    """

    def __init__(self, handle: Any):
        self._handle = handle
        self.data: Dict[str, Any] = json.loads(handle.json())

    def __repr__(self) -> str:
        return f"<rotorsim.CampbellResult {self.data['case']!r}: {len(self.tracks)} modes to {self.data['to_rpm']} rpm>"

    @property
    def speeds_rpm(self) -> Array:
        """The speeds (rpm), float64."""
        return np.asarray(self.data["campbell"]["speeds_rad_s"], dtype=np.float64) * 30.0 / np.pi

    @property
    def tracks(self) -> List[Dict[str, Any]]:
        """One dict per tracked mode: ``track``, ``points`` (one per speed)."""
        return self.data["campbell"]["tracks"]

    def damped_frequency_rad_s(self, track: int) -> Array:
        """The damped natural frequency of mode ``track`` at each speed (rad/s), float64."""
        return np.asarray([p["damped_frequency_rad_s"] for p in self.tracks[track]["points"]], dtype=np.float64)

    @property
    def critical_speeds(self) -> List[Dict[str, Any]]:
        """The crossings of the 1X and 2X lines: ``speed_rpm``, ``harmonic``, ``track``,
        ``whirl``, ``kind``, ``log_decrement``."""
        return self.data["campbell"]["critical_speeds"]

    @property
    def onset_of_instability_rpm(self) -> Optional[float]:
        """The lowest speed at which a mode becomes unstable (rpm), if any in the range."""
        return self.data["campbell"]["onset_of_instability_rpm"]

    def write(self, directory: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the CLI's files into ``directory``: campbell.json, campbell.csv and the
        Campbell and stability plots."""
        self._handle.write(str(directory))


class UnbalanceResult:
    """A steady unbalance response (``rotorsim unbalance-response``): amplitude and phase at each
    reported station against speed, peaks with amplification factors and separation margins.

    Attributes:
        data: unbalance_response.json's content: ``case``, ``operating_rpm``, ``response``
            (``speeds_rpm``, ``probes`` with amplitudes, phases and peaks, ``stability``,
            ``onset_of_instability_rpm``), ``version``.
    """

    def __init__(self, handle: Any):
        self._handle = handle
        self.data: Dict[str, Any] = json.loads(handle.json())

    def __repr__(self) -> str:
        nodes = [p["station"] for p in self.data["response"]["probes"]]
        return f"<rotorsim.UnbalanceResult {self.data['case']!r} at nodes {nodes}>"

    @property
    def speeds_rpm(self) -> Array:
        """The speeds (rpm), float64."""
        return np.asarray(self.data["response"]["speeds_rpm"], dtype=np.float64)

    def probe(self, node: int) -> Dict[str, Any]:
        """The response at station ``node``: ``x_amplitude_m``, ``x_phase_rad``,
        ``y_amplitude_m``, ``y_phase_rad``, ``major_m`` (float64 arrays) and ``peaks``."""
        for p in self.data["response"]["probes"]:
            if p["station"] == node:
                out: Dict[str, Any] = {k: np.asarray(p[k], dtype=np.float64) for k in ("x_amplitude_m", "x_phase_rad", "y_amplitude_m", "y_phase_rad", "major_m")}
                out["peaks"] = p["peaks"]
                return out
        raise KeyError(f"node {node} is not reported (reported: {[p['station'] for p in self.data['response']['probes']]})")

    def write(self, directory: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the CLI's files into ``directory``: unbalance_response.json and .csv, the Bode
        plots and each peak's deflected shape."""
        self._handle.write(str(directory))


class StudyResult:
    """A critical speed map (``rotorsim critical-speeds``) or a static deflection (``rotorsim
    static``) of a finite-element rotor.

    Attributes:
        data: the CLI's JSON file's content (critical_speeds.json: ``case``, ``map`` with
            ``stiffnesses_n_per_m``, ``critical_speeds`` per stiffness and
            ``at_bearing_stiffness``; static.json: ``case``, ``static`` with positions,
            deflections, weight and the bearings' reactions).
    """

    def __init__(self, handle: Any):
        self._handle = handle
        self.data: Dict[str, Any] = json.loads(handle.json())

    def __repr__(self) -> str:
        return f"<rotorsim.StudyResult {self.data['case']!r}: {', '.join(k for k in self.data if k not in ('case', 'version'))}>"

    def write(self, directory: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the CLI's files (JSON, CSV where it has one, figures) into ``directory``."""
        self._handle.write(str(directory))


class WaterfallResult:
    """A start-up's waterfall (``rotorsim waterfall``): full spectra of X + iY over 0.5 s
    windows against speed, at one station.

    Attributes:
        data: ``case``, ``probe`` (a finite-element rotor's, e.g. ``node4``; None for the
            4-DOF rotor), ``window_s`` and the run's ``summary`` (summary.json's keys).
        time_s, speed_rpm, frequency_hz: float64 arrays (window centres, each window's mean
            speed, the frequencies: negative for backward whirl).
        amplitude_m: float64 array, one row per window, one column per frequency.
    """

    def __init__(self, handle: Any):
        self._handle = handle
        self.data: Dict[str, Any] = json.loads(handle.json())
        arrays = handle.arrays()
        self.time_s: Array = arrays["time_s"]
        self.speed_rpm: Array = arrays["speed_rpm"]
        self.frequency_hz: Array = arrays["frequency_hz"]
        self.amplitude_m: Array = arrays["amplitude_m"]

    def __repr__(self) -> str:
        return f"<rotorsim.WaterfallResult {self.data['case']!r}: {len(self.time_s)} windows of {self.data['window_s']} s>"

    def write(self, directory: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the CLI's files into ``directory``: waterfall.csv and the figures."""
        self._handle.write(str(directory))
