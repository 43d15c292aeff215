"""exotendon: the ankle plantarflexors (a Hill-type muscle-tendon unit) beside a clutched
elastic ankle exoskeleton spring, from Python.

    import exotendon
    result = exotendon.sweep()                # the main job: the default stride, 0..1 K_SEE
    print(result.sweet_spot.k_frac)           # the refined sweet spot [K_EXO / K_SEE]
    table = result.summary                    # summary.csv as a pandas DataFrame (or a dict)
    series = result.series(0.5)               # the time series at K_EXO = 0.5 K_SEE

Strides come from files (`load_strides`: a stride CSV, or OpenSim IK/ID files with heel strikes
or a GRF file) or numpy arrays (`strides_from_arrays`, `Stride.from_arrays`), checked as the
program checks its files. `sweep`, `forward`, `design` and `calibrate` are the C++ library's
façade calls (<exotendon/api.h>) with the program's defaults. Errors raise
`exotendon.InputError`, `ParameterError` or `NumericalError` (all `exotendon.Error`) with the
library's message. Long calls release the GIL: calls in several Python threads run at the same
time. docs/python.md has the guide.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Iterable, List, Optional, Sequence, Union

import numpy as np

from . import _core
from ._core import Error, InputError, NumericalError, ParameterError

__all__ = [
    "Error", "InputError", "ParameterError", "NumericalError", "Warning", "Model", "Stride",
    "Strides", "SweepResult", "SweetSpot", "ForwardResult", "DesignResult", "CalibrationResult",
    "sweep", "forward", "design", "calibrate", "load_strides", "strides_from_arrays", "data_dir",
    "default_model", "default_stride", "DEFAULT_STIFFNESS", "DEFAULTS",
]

#: The program's default grid (`exotendon sweep --stiffness 0:0.1:1`): K_EXO / K_SEE, from the
#: library's defaults (api/Defaults.h).
DEFAULT_STIFFNESS = tuple(_core.default_stiffness_grid())
#: The program's other defaults (metabolic model, compensation, share, clutch prominence, side).
DEFAULTS: Dict[str, object] = dict(_core.defaults)

PathLike = Union[str, Path]


def data_dir() -> Path:
    """The project's files shipped with the package (models/, data/)."""
    return Path(__file__).resolve().parent / "share"


@dataclass(frozen=True)
class Warning:  # noqa: A001 (the library's name for it)
    """A warning of the library: a stable `code`, the `parameter` that would change it (the
    library's name, may be empty) and the `text`."""
    code: str
    parameter: str
    text: str

    def __str__(self) -> str:
        return self.text


def _warnings(records) -> List[Warning]:
    return [Warning(*r) for r in records]


class Model:
    """A model file's parameters (JSON, docs/model.md §2) and the skeleton built from them."""

    def __init__(self, core: "_core.Model"):
        self._core = core

    @classmethod
    def from_file(cls, path: PathLike) -> "Model":
        return cls(_core.Model.from_file(str(path)))

    @classmethod
    def from_parameters(cls, parameters: Dict, source: str = "parameters") -> "Model":
        """A model from a dict laid out as a model file (e.g. `Model.parameters` edited)."""
        return cls(_core.Model.from_json(json.dumps(parameters), source))

    @property
    def name(self) -> str:
        return self._core.name

    @property
    def parameters(self) -> Dict:
        """Every parameter, as the model file's JSON (a new dict each time)."""
        return json.loads(self._core.to_json())

    def __repr__(self) -> str:
        return f"exotendon.Model({self.name!r})"


def default_model() -> Model:
    """The main job's model: models/default_stride_calibrated.json (calibrated on the default
    stride, §9)."""
    return Model.from_file(data_dir() / "models" / "default_stride_calibrated.json")


class Stride:
    """One stride: time [s], ankle angle [rad, dorsiflexion positive], net plantarflexion
    moment [N·m, plantarflexion positive]."""

    def __init__(self, core: "_core.Stride"):
        self._core = core

    @classmethod
    def from_arrays(cls, time: Sequence[float], angle: Sequence[float],
                    moment: Sequence[float], *, angle_unit: str = "rad",
                    moment_sign: str = "plantarflexion", periodic: bool = False,
                    model: Optional[Model] = None, source: str = "arrays") -> "Stride":
        """The arrays as one stride, heel strike to heel strike (or, `periodic`, one cycle that
        repeats): `strides_from_arrays` with the heel strikes at the first and last times."""
        t = np.asarray(time, dtype=float)
        strikes = None if periodic or t.ndim != 1 or t.size < 2 else [t[0], t[-1]]
        found = strides_from_arrays(t, angle, moment, angle_unit=angle_unit,
                                    moment_sign=moment_sign, periodic=periodic,
                                    heel_strikes=strikes, model=model, name=source)
        return found[0]

    @classmethod
    def from_csv(cls, path: PathLike, *, periodic: bool = False,
                 model: Optional[Model] = None) -> "Stride":
        """A stride CSV (time, ankle_angle or ankle_angle_deg, pf_moment)."""
        return load_strides(path, periodic=periodic, model=model)[0]

    time = property(lambda self: self._core.time)
    angle = property(lambda self: self._core.angle)
    moment = property(lambda self: self._core.moment)
    periodic = property(lambda self: self._core.periodic)
    period = property(lambda self: self._core.period)
    source = property(lambda self: self._core.source)

    def __len__(self) -> int:
        return len(self._core.time)

    def __repr__(self) -> str:
        return f"exotendon.Stride({self.source!r}, {len(self)} samples)"


class Strides(list):
    """The strides of a trial (a list of Stride) with what was read: `heel_strikes` [s],
    `description`, `files`, `warnings`."""

    def __init__(self, loaded: "_core.LoadedStrides"):
        super().__init__(Stride(s) for s in loaded.strides)
        self.heel_strikes = loaded.heel_strikes
        self.description: str = loaded.description
        self.files: List[str] = list(loaded.files)
        self.warnings = _warnings(loaded.warnings)


def _cutting(periodic: bool, heel_strikes, resample: int, scale_to_mass: float):
    strikes = None if heel_strikes is None else [float(t) for t in heel_strikes]
    return bool(periodic), strikes, int(resample), float(scale_to_mass)


def strides_from_arrays(time: Sequence[float], angle: Sequence[float], moment: Sequence[float],
                        *, angle_unit: str = "rad", moment_sign: str = "plantarflexion",
                        periodic: bool = False, heel_strikes: Optional[Sequence[float]] = None,
                        resample: int = 0, scale_to_mass: float = 0.0,
                        model: Optional[Model] = None, name: str = "arrays") -> Strides:
    """The strides of a trial held in arrays (e.g. IK/ID results), with the checks of a trial's
    files: equal lengths, finite values, uniform time steps, the angle's unit (`angle_unit`
    "rad" or "deg", never guessed: radians beyond ±90° or degrees spanning too little are
    refused), the moment's sign (`moment_sign` "plantarflexion" or "opensim", dorsiflexion
    positive as OpenSim's inverse dynamics gives it), the moment's size against the model's
    body mass. Cut at `heel_strikes` [s] (two or more) or taken as one `periodic` stride."""
    model = model or default_model()
    loaded = _core.strides_from_arrays(
        model._core, np.asarray(time, dtype=float), np.asarray(angle, dtype=float),
        np.asarray(moment, dtype=float), angle_unit, moment_sign,
        *_cutting(periodic, heel_strikes, resample, scale_to_mass), name)
    return Strides(loaded)


def load_strides(stride: Optional[PathLike] = None, *, kinematics: Optional[PathLike] = None,
                 moments: Optional[PathLike] = None, grf: Optional[PathLike] = None,
                 grf_column: str = "", grf_threshold: Optional[float] = None,
                 heel_strikes: Optional[Sequence[float]] = None, periodic: bool = False,
                 resample: int = 0, side: Optional[str] = None, angle_column: str = "",
                 moment_column: str = "", scale_to_mass: float = 0.0,
                 model: Optional[Model] = None) -> Strides:
    """The strides of files, read as `exotendon sweep` reads them: a stride CSV (`stride`), or
    OpenSim inverse kinematics and dynamics (`kinematics`, `moments`: .mot/.sto/CSV) cut at the
    heel strikes of a GRF file (`grf`), at `heel_strikes` [s], or taken as `periodic`."""
    model = model or default_model()
    files = _core.StrideFiles()
    files.stride = "" if stride is None else str(stride)
    files.kinematics = "" if kinematics is None else str(kinematics)
    files.moments = "" if moments is None else str(moments)
    files.grf = "" if grf is None else str(grf)
    files.grf_column = grf_column
    if grf_threshold is not None:
        files.grf_threshold = float(grf_threshold)
    if side is not None:
        files.side = side
    files.angle_column = angle_column
    files.moment_column = moment_column
    if not files.stride and not files.kinematics and not files.moments:
        raise InputError("load_strides: give a stride CSV or kinematics and moments files "
                         "(default_stride() is the embedded default stride)")
    loaded = _core.load_strides(model._core, files,
                                *_cutting(periodic, heel_strikes, resample, scale_to_mass))
    return Strides(loaded)


def default_stride() -> Stride:
    """The embedded default stride (data/default_stride.csv, periodic: the main job's)."""
    return Stride.from_csv(data_dir() / "data" / "default_stride.csv", periodic=True)


def _stride_list(strides: Union[None, Stride, Iterable[Stride]]) -> List["_core.Stride"]:
    if strides is None:
        return [default_stride()._core]
    if isinstance(strides, Stride):
        return [strides._core]
    return [s._core for s in strides]


def _frame(columns: Dict[str, np.ndarray]):
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


@dataclass(frozen=True)
class SweetSpot:
    """The stiffness of least total cost: `k_frac` [K_EXO / K_SEE] (refined by a parabola when
    interior), its cost [J] and cost relative to no exo; the grid point; the edge flag."""
    k_frac: float
    cost_J: float
    cost_rel: float
    refined: bool
    grid_k_frac: float
    grid_cost_J: float
    at_grid_edge: bool
    k_Nm_per_rad: float


class SweepResult:
    """A stiffness sweep: `summary` (summary.csv: one row per stiffness), `series(k)` (the time
    series at stiffness k), `sweet_spot`, `at(k)` (summary.csv's row at k), `warnings`."""

    def __init__(self, core: "_core.SweepResult"):
        self._core = core
        self.k_fractions = core.k_fractions
        self.labels: List[str] = list(core.summary_labels)
        self.rows = core.summary_rows
        spot = core.sweet_spot
        k_rot = spot["k_frac"] * spot["tendon_stiffness_N_per_m"] * spot["mean_moment_arm_m"] ** 2
        self.sweet_spot = SweetSpot(spot["k_frac"], spot["cost_J"], spot["cost_rel"],
                                    spot["refined"], spot["grid_k_frac"], spot["grid_cost_J"],
                                    spot["at_grid_edge"], k_rot)
        self.warnings = _warnings(core.warnings)

    @property
    def summary(self):
        """summary.csv as a pandas DataFrame when pandas is installed, else a dict of arrays."""
        return _frame({label: self.rows[:, j].copy() for j, label in enumerate(self.labels)})

    def at(self, k: float) -> Dict[str, float]:
        """summary.csv's row at K_EXO / K_SEE = k (a KeyError when k is not on the grid)."""
        hits = np.flatnonzero(np.isclose(self.k_fractions, k, rtol=0, atol=1e-12))
        if hits.size == 0:
            raise KeyError(f"no stiffness {k} in the sweep (it has {list(self.k_fractions)})")
        row = self.rows[int(hits[0])]
        return {label: float(row[j]) for j, label in enumerate(self.labels)}

    def series(self, k: float, stride: int = 0):
        """The time series of stride `stride` at K_EXO / K_SEE = k (the series/ files' columns)."""
        return _frame(self._core.series(float(k), int(stride)))

    def __repr__(self) -> str:
        return (f"exotendon.SweepResult({len(self.k_fractions)} stiffnesses, "
                f"sweet spot {self.sweet_spot.k_frac:.4g} K_SEE)")


def sweep(model: Optional[Model] = None, strides: Union[None, Stride, Iterable[Stride]] = None,
          stiffness: Optional[Sequence[float]] = None, *,
          stiffness_rot: Optional[Sequence[float]] = None,
          metabolics: Optional[str] = None, compensation: Optional[str] = None,
          passive_excess: Optional[str] = None, speed: float = 0.0,
          keep_series: bool = True) -> SweepResult:
    """Inverse replay over a stiffness sweep (docs/model.md §5-§7). With no arguments: the main
    job (`exotendon sweep`): the default model on the default stride over 0, 0.1, ..., 1 K_SEE.
    `stiffness` is K_EXO / K_SEE; `stiffness_rot` [N·m/rad] replaces it. K_EXO = 0 is always
    swept (the reference of every relative value). `metabolics`, `compensation` and
    `passive_excess` (None: the program's defaults) take the names of `exotendon sweep`'s
    options; `speed` [m/s] gives the cost per distance (unknown, NaN, without it)."""
    model = model or default_model()
    grid = [] if stiffness_rot is not None else [float(k) for k in (stiffness or DEFAULT_STIFFNESS)]
    rot = [float(k) for k in stiffness_rot] if stiffness_rot is not None else []
    choices = _core.RunChoices()
    choices.metabolics, choices.compensation = metabolics, compensation
    choices.passive_excess, choices.speed = passive_excess, float(speed)
    return SweepResult(_core.sweep(model._core, _stride_list(strides), grid, rot, choices,
                                   bool(keep_series)))


def _table(labels: Sequence[str], rows: np.ndarray):
    return _frame({label: rows[:, j].copy() for j, label in enumerate(labels)})


class ForwardResult:
    """One stride simulated forward at one stiffness: `summary` (strides.csv's columns, one row
    per simulated stride), `series(i)` (the time series of simulated stride i), `integrator`
    (CVODE's counts), `max_angle_deviation_rad` (free mode), `warnings`."""

    def __init__(self, core: "_core.ForwardResult"):
        self._core = core
        self.k_frac: float = core.k_frac
        self.labels: List[str] = list(core.summary_labels)
        self.rows = core.summary_rows
        self.integrator: Dict[str, int] = dict(core.integrator)
        self.max_angle_deviation_rad = core.max_angle_deviation_rad
        self.warnings = _warnings(core.warnings)

    @property
    def summary(self):
        return _table(self.labels, self.rows)

    def series(self, stride: int = 0):
        return _frame(self._core.series(int(stride)))

    def __repr__(self) -> str:
        return f"exotendon.ForwardResult(k {self.k_frac:g} K_SEE, {len(self.rows)} stride(s))"


def forward(k_frac: float, stride: Optional[Stride] = None, model: Optional[Model] = None, *,
            activation: str = "inverse", activation_k: float = 0.0, mode: str = "prescribed",
            strides: int = 1, passive_excess: Optional[str] = None,
            speed: float = 0.0) -> ForwardResult:
    """`stride` (default: the default stride) simulated forward (§8) at K_EXO = k_frac·K_SEE,
    driven by the inverse replay's activation at `activation_k`·K_SEE (`activation="inverse"`,
    the program's default: the no-exo activation) or at the simulated stiffness ("same-k");
    `mode` "prescribed" (the data's kinematics) or "free"; `strides` in a row."""
    model = model or default_model()
    stride = stride or default_stride()
    choices = _core.ForwardChoices()
    choices.activation, choices.activation_k = activation, float(activation_k)
    choices.mode, choices.stride_count = mode, int(strides)
    choices.passive_excess, choices.speed = passive_excess, float(speed)
    return ForwardResult(_core.forward(model._core, stride._core, float(k_frac), choices))


class DesignResult:
    """A design map (docs/design.md): `table` (one row per design: its parameters, `feasible`,
    the mean summary), `optimum`, `best_linear` (the best linear auto-clutch spring),
    `no_exo_w_total_J`, `describe()` (the program's text), `warnings`."""

    def __init__(self, core: "_core.DesignResult"):
        self._core = core
        self.rows: List[Dict[str, float]] = list(core.rows)
        self.optimum: Dict[str, float] = dict(core.optimum)
        self.best_linear: Dict[str, float] = dict(core.best_linear)
        self.no_exo_w_total_J: float = core.no_exo_w_total_J
        self.skipped: int = core.skipped
        self.warnings = _warnings(core.warnings)

    @property
    def table(self):
        if not self.rows:
            return _frame({})
        return _frame({key: np.array([r[key] for r in self.rows]) for key in self.rows[0]})

    def describe(self) -> str:
        return self._core.describe()


def design(spec: Union[Dict, PathLike], strides: Union[None, Stride, Iterable[Stride]] = None,
           model: Optional[Model] = None, *, speed: float = 0.0, threads: int = 1) -> DesignResult:
    """The design map of `spec` (a design file's path, or a dict laid out as one: docs/design.md)
    on `strides` (default: the default stride), checked as `exotendon design` checks its file;
    `threads` evaluate designs at once (1: the calling thread)."""
    model = model or default_model()
    if isinstance(spec, dict):
        text, source = json.dumps(spec), "spec"
    else:
        text, source = "", str(spec)  # read by the library (its errors name the file)
    return DesignResult(_core.design(model._core, _stride_list(strides), text, source,
                                     float(speed), int(threads)))


class CalibrationResult:
    """A calibration (§9): `model` (the fitted Model), `parameters` (each: name, unit, start,
    value, bounds, fitted), `status`, `evaluations`, `moment_rms_Nm`, `describe()`, `warnings`."""

    def __init__(self, core: "_core.CalibrationResult"):
        self._core = core
        self.model = Model(core.model)
        self.parameters: List[Dict] = list(core.parameters)
        self.status: str = core.status
        self.evaluations: int = core.evaluations
        self.moment_rms_Nm: float = core.moment_rms_Nm
        self.warnings = _warnings(core.warnings)

    def describe(self) -> str:
        return self._core.describe()


def calibrate(strides: Union[None, Stride, Iterable[Stride]] = None,
              model: Optional[Model] = None, *, max_evaluations: int = 3000,
              fit_rest_length: bool = False, identifiability: bool = True,
              threads: int = 1) -> CalibrationResult:
    """`model` (default: models/baseline.json, M_bio, the program's start) fitted to
    `strides` (default: the default stride) as `exotendon calibrate` fits it (§9)."""
    model = model or Model.from_file(data_dir() / "models" / "baseline.json")
    return CalibrationResult(_core.calibrate(model._core, _stride_list(strides),
                                             int(max_evaluations), bool(fit_rest_length),
                                             bool(identifiability), int(threads)))
