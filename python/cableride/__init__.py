"""cableride: models of cable-riding robots, from Python.

The numbers come from the Rust library (the compiled module ``cableride._core``); this package
adds keyword arguments, result dataclasses, numpy conversion and pandas tables. Units are SI
(m, s, kg, N) unless a name says otherwise (``_hz``, ``_deg``). Bad input raises ``ValueError``
with the library's one-line message (the parameter, its value and the allowed range).

>>> import cableride
>>> zv = cableride.shaper("zv", frequency_hz=0.4747)
>>> ride = cableride.simulate(**{"command.max_velocity": 0.4})
>>> table = cableride.sweep(axes={"command.distance": [2.0, 2.5, 3.0]})
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import (
    TYPE_CHECKING,
    Any,
    Dict,
    List,
    Mapping,
    Optional,
    Sequence,
    Tuple,
    Type,
    TypeVar,
    Union,
)

import numpy as np
import numpy.typing as npt

from . import _core
from ._core import Catenary, Command, Shaper, StreamingFilter

if TYPE_CHECKING:
    import pandas as pd

__version__: str = _core.__version__

FloatArray = npt.NDArray[np.float64]
ArrayLike = npt.ArrayLike
AxisValues = Union[str, Sequence[float], Sequence[str], "npt.NDArray[Any]"]
ScenarioLike = Union[None, str, "os.PathLike[str]", Mapping[str, Any], "Scenario"]

DEFAULT_VTOL: float = 0.05
"""Default residual-vibration tolerance of the EI family, SI and recommend."""

__all__ = [
    "Candidate",
    "Catenary",
    "Command",
    "DEFAULT_VTOL",
    "Identification",
    "IdentifiedMode",
    "RideResult",
    "Run",
    "Scenario",
    "Shaper",
    "SpectrumPeak",
    "StreamingFilter",
    "bang_coast_bang",
    "cable_response",
    "CableResponse",
    "CableModes",
    "CableComparison",
    "cable_compare",
    "CableStatic",
    "cable_modes",
    "cable_static",
    "command_from_steps",
    "identify",
    "identify_spectrum",
    "MovePlan",
    "PlannedMove",
    "plan",
    "CoupledModes",
    "ModesAtPosition",
    "modes",
    "recommend",
    "residual_vibration",
    "shaper",
    "simulate",
    "sweep",
]


def _float_array(name: str, values: ArrayLike, *, allow_empty: bool = False) -> FloatArray:
    """``values`` as a contiguous 1-D float64 array; ValueError naming ``name`` otherwise."""
    try:
        arr = np.asarray(values)
    except Exception as exc:  # ragged nested lists and the like
        raise ValueError(f"{name}: not an array of numbers ({exc})") from None
    if arr.dtype.kind not in "biuf":
        raise ValueError(f"{name}: dtype {arr.dtype} is not a real number type (int or float)")
    if arr.ndim == 0:
        arr = arr.reshape(1)
    if arr.ndim != 1:
        raise ValueError(f"{name}: shape {arr.shape} is not 1-D")
    if arr.size == 0 and not allow_empty:
        raise ValueError(f"{name}: the array is empty")
    return np.ascontiguousarray(arr, dtype=np.float64)


# ---------------------------------------------------------------------------------- shaping


def shaper(
    kind: str,
    frequency_hz: Optional[float] = None,
    damping: float = 0.0,
    vtol: float = DEFAULT_VTOL,
    *,
    band_hz: Optional[Tuple[float, float]] = None,
    times_s: Optional[ArrayLike] = None,
    amplitudes: Optional[ArrayLike] = None,
) -> Shaper:
    """An input shaper: ``kind`` in zv, zvd, zvdd, zvddd, mzv, ei, ei2, ei3, umzv (needs
    ``frequency_hz``), ``si`` (needs ``band_hz=(low, high)``) or ``custom`` (needs ``times_s``
    and ``amplitudes``). The result has ``times_s``, ``amplitudes`` and ``duration_s``."""
    name = kind.strip().lower()
    if name == "si":
        if band_hz is None:
            raise ValueError("shaper 'si' needs band_hz=(low_hz, high_hz)")
        low, high = band_hz
        return _core.design_si(float(low), float(high), float(damping), float(vtol))
    if name == "custom":
        if times_s is None or amplitudes is None:
            raise ValueError("shaper 'custom' needs times_s and amplitudes")
        return _core.shaper_from_impulses(
            _float_array("times_s", times_s), _float_array("amplitudes", amplitudes)
        )
    if frequency_hz is None:
        raise ValueError(f"shaper {kind!r} needs frequency_hz (the mode's natural frequency)")
    return _core.design_shaper(name, float(frequency_hz), float(damping), float(vtol))


def residual_vibration(shaper: Shaper, frequency_hz: ArrayLike, damping: float = 0.0) -> FloatArray:
    """Residual vibration V of ``shaper`` at each frequency (Hz) for modes of damping
    ``damping``: the sensitivity curve on any numpy frequency array (1 = as unshaped)."""
    return shaper.residual_vibration(_float_array("frequency_hz", frequency_hz), float(damping))


@dataclass(frozen=True)
class Candidate:
    """One shaper ranked by :func:`recommend`."""

    rank: int
    kind: str
    meets_tolerance: bool
    design_frequency_hz: float
    duration_s: float
    max_residual_vibration: float
    negative_impulses: bool
    shaper: Shaper


def recommend(
    band_hz: Tuple[float, float], damping: float = 0.0, vtol: float = DEFAULT_VTOL
) -> List[Candidate]:
    """Every shaper ranked for the uncertain band (shortest first among those meeting
    ``vtol`` over it), as the CLI's ``shaper recommend``."""
    low, high = band_hz
    return [
        Candidate(**c)
        for c in _core.recommend_shapers(float(low), float(high), float(damping), float(vtol))
    ]


def bang_coast_bang(
    distance_m: float, max_velocity_m_per_s: float, max_acceleration_m_per_s2: float
) -> Command:
    """The rest-to-rest trapezoidal-velocity move (exact acceleration steps); shape it with
    ``command.shaped(shaper)``."""
    return _core.bang_coast_bang(
        float(distance_m), float(max_velocity_m_per_s), float(max_acceleration_m_per_s2)
    )


def command_from_steps(step_times_s: ArrayLike, step_accelerations_m_per_s2: ArrayLike) -> Command:
    """A piecewise-constant acceleration command from its jumps (times in s, jumps in m/s²)."""
    return _core.command_from_steps(
        _float_array("step_times_s", step_times_s),
        _float_array("step_accelerations_m_per_s2", step_accelerations_m_per_s2),
    )


# ---------------------------------------------------------------------------------- cables


@dataclass(frozen=True)
class CableResponse:
    """A cable model's response to the moving load: samples of time, load position and the
    deflection under the load (positive down), and its summary numbers."""

    model: str
    time_s: FloatArray = field(repr=False)
    load_x_m: FloatArray = field(repr=False)
    deflection_down_m: FloatArray = field(repr=False)
    max_deflection_under_load_m: float
    residual_amplitude_m: float
    fundamental_frequency_hz: float
    span_m: float
    speed_m_per_s: float


def cable_response(
    model: str = "two-spring-corrected",
    preset: str = "table4",
    *,
    step_m: Optional[float] = None,
    modes: Optional[int] = None,
    points: Optional[int] = None,
    moving_mass: Optional[bool] = None,
    continuous: Optional[bool] = None,
    segments: Optional[int] = None,
    **parameters: float,
) -> CableResponse:
    """The moving-load response of ``model`` (two-spring, two-spring-corrected, beam,
    beam-as-published, string, lumped-mass) on ``preset`` (thesis-rod, table1, table2, table4,
    table9, aster570, drake, …) with case parameters overridden by keyword (``span=``,
    ``sag=``, ``load_mass=``, ``speed=``, ``start_x=``, ``distance=``, …; SI units)."""
    params = {k: float(v) for k, v in parameters.items()}
    r = _core.cable_response(
        model, preset, params, step_m, modes, points, moving_mass, continuous, segments
    )
    return CableResponse(**r)


@dataclass(frozen=True)
class CableComparison:
    """Two cable models on one case, on a common grid of load positions: RMSE (m), its
    normalisations (÷ span as published, ÷ the reference's peak), the peaks, both deflections."""

    reference_model: str
    other_model: str
    span_m: float
    speed_m_per_s: float
    grid_start_x_m: float
    grid_end_x_m: float
    rmse_m: float
    rmse_over_span_percent_as_published: float
    rmse_over_reference_peak: float
    reference_peak_m: float
    other_peak_m: float
    load_x_m: FloatArray = field(repr=False)
    reference_deflection_down_m: FloatArray = field(repr=False)
    other_deflection_down_m: FloatArray = field(repr=False)


def cable_compare(
    reference: str = "beam",
    other: str = "two-spring",
    preset: str = "table4",
    *,
    grid_points: int = 2001,
    step_m: Optional[float] = None,
    modes: Optional[int] = None,
    points: Optional[int] = None,
    moving_mass: Optional[bool] = None,
    continuous: Optional[bool] = None,
    segments: Optional[int] = None,
    **parameters: float,
) -> CableComparison:
    """The comparison study of two cable models on one case (the CLI's ``cable compare``)."""
    params = {k: float(v) for k, v in parameters.items()}
    return CableComparison(**_core.cable_compare(
        reference, other, preset, params, int(grid_points), step_m, modes, points,
        moving_mass, continuous, segments,
    ))


@dataclass(frozen=True)
class CableStatic:
    """The elastic catenary under the robot's weight (exact statics): deflection under the
    load, tensions, Irvine's λ², the linear theory's deflection and its relative error; the
    deflection profile over x/L when asked for."""

    deflection_under_load_m: float
    horizontal_tension_n: float
    unloaded_horizontal_tension_n: float
    unstretched_length_m: float
    support_tension_left_n: float
    support_tension_right_n: float
    irvine_lambda_squared: float
    linear_deflection_m: float
    linear_relative_error: float
    load_mass_kg: float
    span_m: float
    profile_x_over_span: Optional[FloatArray] = field(default=None, repr=False)
    profile_deflection_m: Optional[FloatArray] = field(default=None, repr=False)
    profile_linear_deflection_m: Optional[FloatArray] = field(default=None, repr=False)


def cable_static(
    preset: str = "table4",
    *,
    load_position: float = 0.5,
    profile_points: Optional[int] = None,
    **parameters: float,
) -> CableStatic:
    """The exact static deflection of the elastic catenary under the robot standing at
    ``load_position`` (x/L) on ``preset`` with case parameters overridden by keyword."""
    params = {k: float(v) for k, v in parameters.items()}
    return CableStatic(**_core.cable_static(preset, params, float(load_position), profile_points))


@dataclass(frozen=True)
class CableModes:
    """Irvine's λ² and the unloaded cable's natural frequencies (Hz) by family."""

    irvine_lambda_squared: float
    in_plane_symmetric_hz: FloatArray
    in_plane_antisymmetric_hz: FloatArray
    out_of_plane_hz: FloatArray
    horizontal_tension_n: float
    wave_speed_m_per_s: float
    sag_within_range: bool


def cable_modes(preset: str = "table4", *, count: int = 3, **parameters: float) -> CableModes:
    """Irvine's linear theory of the cable ``preset`` (parameters overridden by keyword): λ²
    and the first ``count`` frequencies of each family."""
    params = {k: float(v) for k, v in parameters.items()}
    return CableModes(**_core.cable_modes(preset, params, int(count)))


# ---------------------------------------------------------------------------------- rides


def _override_text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, np.integer, np.floating)):
        return repr(float(value)) if isinstance(value, (float, np.floating)) else str(int(value))
    return str(value)


def _flatten(prefix: str, values: Mapping[str, Any], out: List[str]) -> None:
    for key, value in values.items():
        dotted = f"{prefix}{key}"
        if isinstance(value, Mapping):
            _flatten(dotted + ".", value, out)
        else:
            out.append(f"{dotted}={_override_text(value)}")


def _overrides(values: Mapping[str, Any]) -> List[str]:
    """Dotted-key overrides as the CLI's ``--set KEY=VALUE`` texts; ``a__b`` means ``a.b``."""
    out: List[str] = []
    _flatten("", {k.replace("__", "."): v for k, v in values.items()}, out)
    return out


class Scenario:
    """A ride scenario: TOML text (or the defaults) plus dotted-key overrides. Pickles as its
    text, so it travels to process-based workers.

    ``Scenario("ride.toml")``, ``Scenario({"command": {"max_velocity": 0.4}})``,
    ``Scenario(**{"command.max_velocity": 0.4})``.
    """

    __slots__ = ("text", "overrides", "source")

    def __init__(self, scenario: ScenarioLike = None, /, **overrides: Any) -> None:
        self.text: Optional[str]
        self.overrides: Tuple[str, ...]
        self.source: str
        extra = _overrides(overrides)
        if isinstance(scenario, Scenario):
            self.text, self.source = scenario.text, scenario.source
            self.overrides = tuple(scenario.overrides) + tuple(extra)
            return
        if scenario is None:
            self.text, self.source, base = None, "defaults", []
        elif isinstance(scenario, Mapping):
            self.text, self.source, base = None, "dict", _overrides(scenario)
        elif isinstance(scenario, (str, os.PathLike)):
            path = os.fspath(scenario)
            try:
                with open(path, encoding="utf-8") as f:
                    self.text = f.read()
            except OSError as exc:
                raise ValueError(f"scenario {path}: {exc.strerror}") from None
            self.source, base = path, []
        else:
            raise ValueError(
                f"scenario: {type(scenario).__name__} is not a path, a dict or a Scenario"
            )
        self.overrides = tuple(base) + tuple(extra)

    @classmethod
    def from_toml(cls, text: str, **overrides: Any) -> "Scenario":
        """A scenario from TOML text."""
        s = cls(None, **overrides)
        s.text, s.source = text, "text"
        return s

    def to_toml(self) -> str:
        """The resolved scenario as TOML: every key, defaults filled in (checks it)."""
        return _core.resolved_scenario_toml(self.text, list(self.overrides))

    def __getstate__(self) -> Tuple[Optional[str], Tuple[str, ...], str]:
        return (self.text, self.overrides, self.source)

    def __setstate__(self, state: Tuple[Optional[str], Tuple[str, ...], str]) -> None:
        self.text, self.overrides, self.source = state

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Scenario) and self.__getstate__() == other.__getstate__()

    def __hash__(self) -> int:
        return hash(self.__getstate__())

    def __repr__(self) -> str:
        return f"Scenario(source={self.source!r}, overrides={list(self.overrides)!r})"


_T = TypeVar("_T")


def _from_dict(cls: Type[_T], values: Dict[str, Any]) -> _T:
    """An instance of the dataclass ``cls`` from a dict of its fields, without running
    ``__init__`` (a frozen dataclass sets each field through ``object.__setattr__``; for a
    ride's two 24-field runs that was most of the Python layer's cost). Fields missing from
    ``values`` read their default, the dataclass's class attribute."""
    obj = object.__new__(cls)
    obj.__dict__.update(values)
    return obj


def _scenario(scenario: ScenarioLike, overrides: Mapping[str, Any]) -> Scenario:
    return Scenario(scenario, **overrides)


def _wrap_error(scenario: Scenario, exc: ValueError) -> ValueError:
    if scenario.text is not None and scenario.source not in ("text", "dict"):
        return ValueError(f"in scenario {scenario.source}: {exc}")
    return exc


@dataclass(frozen=True)
class Run:
    """One ride (unshaped or shaped): the metrics (deg, s) and, when the scenario records
    them (``solver.sample_interval`` > 0), the time series as numpy arrays."""

    shaper: str
    command_duration_s: float
    time_penalty_s: float
    transient_peak_deg: float
    residual_amplitude_deg: float
    residual_peak_to_peak_deg: float
    residual_window_max_deg: float
    residual_window_peak_to_peak_deg: float
    linear_transient_peak_deg: float
    linear_residual_amplitude_deg: float
    rotates: bool
    quiet_time_s: float
    accepted_steps: int
    rejected_steps: int
    rhs_evaluations: int
    time_s: Optional[FloatArray] = field(default=None, repr=False)
    theta_deg: Optional[FloatArray] = field(default=None, repr=False)
    theta_minus_eq_deg: Optional[FloatArray] = field(default=None, repr=False)
    theta_rate_deg_per_s: Optional[FloatArray] = field(default=None, repr=False)
    command_acceleration_m_per_s2: Optional[FloatArray] = field(default=None, repr=False)
    command_velocity_m_per_s: Optional[FloatArray] = field(default=None, repr=False)
    pivot_acceleration_x_m_per_s2: Optional[FloatArray] = field(default=None, repr=False)
    pivot_acceleration_y_m_per_s2: Optional[FloatArray] = field(default=None, repr=False)
    l_act_m: Optional[FloatArray] = field(default=None, repr=False)


@dataclass(frozen=True)
class RideResult:
    """A scenario ridden: the robot's rocking frequency and equilibrium, the shaper's design
    mode, and the runs (unshaped first when compared)."""

    natural_frequency_hz: float
    equilibrium_angle_deg: float
    shaper_frequency_hz: float
    shaper_damping: float
    start_arc_length_m: float
    runs: List[Run]

    @property
    def unshaped(self) -> Optional[Run]:
        """The unshaped run, if the scenario has one."""
        return next((r for r in self.runs if r.shaper == "none"), None)

    @property
    def shaped(self) -> Optional[Run]:
        """The shaped run, if the scenario has one."""
        return next((r for r in self.runs if r.shaper != "none"), None)


def simulate(scenario: ScenarioLike = None, /, **overrides: Any) -> RideResult:
    """Rides a scenario, unshaped vs shaped (the CLI's ``simulate``). ``scenario``: a TOML
    path, a dict of (dotted or nested) keys, a :class:`Scenario`, or None for the defaults;
    ``overrides``: dotted keys, e.g. ``simulate(**{"command.max_velocity": 0.4})`` or
    ``simulate(command__max_velocity=0.4)``. Runs with the GIL released."""
    # The defaults need no Scenario object (the common benchmark case).
    text: Optional[str] = None
    ovr: List[str] = []
    sc: Optional[Scenario] = None
    if scenario is not None or overrides:
        sc = _scenario(scenario, overrides)
        text, ovr = sc.text, list(sc.overrides)
    try:
        raw = _core.simulate(text, ovr)
    except ValueError as exc:
        raise (exc if sc is None else _wrap_error(sc, exc)) from None
    raw["runs"] = [_from_dict(Run, r) for r in raw["runs"]]
    return _from_dict(RideResult, raw)


# ---------------------------------------------------------------------------------- sweeps


SweepSpec = Tuple[Optional[str], List[str], List[Tuple[str, Any]]]


def _axes(axes: Optional[Mapping[str, AxisValues]]) -> List[Tuple[str, Any]]:
    out: List[Tuple[str, Any]] = []
    for key, values in (axes or {}).items():
        if isinstance(values, str):
            out.append((key, values))
            continue
        arr = np.asarray(values)
        if arr.ndim != 1:
            raise ValueError(f"axis {key}: shape {arr.shape} is not 1-D")
        if arr.dtype.kind in "biuf":
            out.append((key, [float(v) for v in arr]))
        elif arr.dtype.kind in "UO":
            out.append((key, [str(v) for v in arr]))
        else:
            raise ValueError(f"axis {key}: dtype {arr.dtype} is neither numbers nor strings")
    return out


def _sweep_spec(
    scenario: ScenarioLike, axes: Optional[Mapping[str, AxisValues]], overrides: Mapping[str, Any]
) -> Tuple[Scenario, SweepSpec]:
    sc = _scenario(scenario, overrides)
    return sc, (sc.text, list(sc.overrides), _axes(axes))


def _frame(raw: Mapping[str, Any]) -> "pd.DataFrame":
    import pandas as pd

    data = dict(raw["data"])
    for name, col in data.items():
        if isinstance(col, list):
            # A failed point's text cell is missing, as an empty CSV cell reads back (NaN).
            # Text columns are object columns whatever pandas infers, so batches of a
            # distributed sweep (some with failed points only) concatenate to the same dtypes.
            data[name] = pd.Series([math.nan if v is None else v for v in col], dtype=object)
    return pd.DataFrame(data, columns=list(raw["columns"]))


def _sweep_table(spec: SweepSpec, start: int, stop: Optional[int], threads: Optional[int]) -> "pd.DataFrame":
    text, overrides, axes = spec
    return _frame(_core.sweep_table(text, overrides, axes, start, stop, threads))


def sweep(
    scenario: ScenarioLike = None,
    /,
    axes: Optional[Mapping[str, AxisValues]] = None,
    *,
    threads: Optional[int] = None,
    **overrides: Any,
) -> "pd.DataFrame":
    """The ride over the cartesian grid of ``axes`` (``{"command.distance": numpy_array,
    "shaper.kind": ["zv", "zvd"], "command.max_velocity": "0.3:0.6:0.01"}``; a string is the
    CLI's ``--axis`` spec), after the scenario file's own ``[sweep]`` axes. Returns a
    ``pandas.DataFrame`` with the CLI's CSV columns (point, axis keys, shaper, …, status,
    message), last axis fastest. Runs on ``threads`` rayon threads (default: all cores) with
    the GIL released."""
    sc, spec = _sweep_spec(scenario, axes, overrides)
    try:
        return _sweep_table(spec, 0, None, threads)
    except ValueError as exc:
        raise _wrap_error(sc, exc) from None


def sweep_points(
    scenario: ScenarioLike = None,
    /,
    axes: Optional[Mapping[str, AxisValues]] = None,
    **overrides: Any,
) -> int:
    """Number of points of the sweep (checks the scenario and the axes)."""
    sc, (text, ovr, ax) = _sweep_spec(scenario, axes, overrides)
    try:
        return _core.sweep_points(text, ovr, ax)
    except ValueError as exc:
        raise _wrap_error(sc, exc) from None


# ---------------------------------------------------------------------------------- identify


@dataclass(frozen=True)
class IdentifiedMode:
    """One identified mode: frequency (Hz) and damping ratio with standard errors, 95 %
    intervals and Cramér–Rao bounds; amplitude (angle unit) and phase at the window start."""

    frequency_hz: float
    frequency_hz_std: float
    frequency_hz_ci95: Tuple[float, float]
    frequency_hz_crb: float
    damping_ratio: float
    damping_ratio_std: float
    damping_ratio_ci95: Tuple[float, float]
    damping_ratio_crb: float
    amplitude: float
    amplitude_std: float
    phase_rad: float


@dataclass(frozen=True)
class Identification:
    """The fit of a free decay (modes largest first), with its residual and warnings."""

    modes: List[IdentifiedMode]
    offset: float
    drift: float
    rms_residual: float
    noise_std: float
    window_s: Tuple[float, float]
    samples: int
    iterations: int
    reliable: bool
    warnings: List[str]
    fitted: FloatArray = field(repr=False)

    @property
    def primary(self) -> IdentifiedMode:
        """The largest-amplitude mode."""
        return self.modes[0]


def identify(
    time_s: ArrayLike,
    signal: ArrayLike,
    *,
    from_s: Optional[float] = None,
    to_s: Optional[float] = None,
    sensor: str = "angle",
    modes: int = 1,
    angle_unit_rad: float = math.pi / 180.0,
) -> Identification:
    """Rocking frequency and damping with 95 % intervals from a measured free decay
    (``sensor`` = angle or rate; ``modes`` = 0 for automatic; the window
    [``from_s``, ``to_s``] defaults to the whole record)."""
    r = _core.identify_fit(
        _float_array("time_s", time_s),
        _float_array("signal", signal),
        from_s,
        to_s,
        sensor,
        int(modes),
        float(angle_unit_rad),
    )
    r["modes"] = [
        IdentifiedMode(
            **{
                **m,
                "frequency_hz_ci95": tuple(m["frequency_hz_ci95"]),
                "damping_ratio_ci95": tuple(m["damping_ratio_ci95"]),
            }
        )
        for m in r["modes"]
    ]
    r["window_s"] = tuple(r["window_s"])
    return Identification(**r)


@dataclass(frozen=True)
class SpectrumPeak:
    """The Welch-spectrum peak: frequency, bin width, half-power bandwidth, damping (None
    when the peak is narrower than 4 bins), and the spectrum itself."""

    frequency_hz: float
    bin_width_hz: float
    half_power_bandwidth_hz: float
    damping_ratio: Optional[float]
    segments: int
    window_s: Tuple[float, float]
    psd_frequency_hz: FloatArray = field(repr=False)
    psd_density: FloatArray = field(repr=False)


def identify_spectrum(
    time_s: ArrayLike,
    signal: ArrayLike,
    *,
    from_s: Optional[float] = None,
    to_s: Optional[float] = None,
    segment_s: Optional[float] = None,
) -> SpectrumPeak:
    """The rocking frequency (and damping, when resolved) from the Welch spectrum's peak."""
    r = _core.identify_spectrum(
        _float_array("time_s", time_s), _float_array("signal", signal), from_s, to_s, segment_s
    )
    r["window_s"] = tuple(r["window_s"])
    return SpectrumPeak(**r)


# ---------------------------------------------------------------------------------- planning


@dataclass(frozen=True)
class PlannedMove:
    """One move of a plan (the optimum or a candidate): its duration, worst linear residual
    over the band (deg) at which frequency, the nonlinear ride's residual (NaN unchecked),
    peaks, whether it keeps the limits and the tolerance, and the acceleration command."""

    name: str
    duration_s: float
    worst_residual_deg: float
    worst_frequency_hz: float
    nonlinear_residual_deg: float
    peak_acceleration_m_per_s2: float
    peak_velocity_m_per_s: float
    within_limits: bool
    meets_tolerance: bool
    command: Command


@dataclass(frozen=True)
class MovePlan:
    """The fastest move below the tolerance (``optimum``, from the conic ``grid`` or a
    ``candidate``) beside every candidate (shapers, SI, tuned speed)."""

    optimum: PlannedMove
    source: str
    source_candidate: Optional[str]
    candidates: List[PlannedMove]
    tolerance_deg: float
    lower_bound_s: float
    gain_deg_per_m_s2: float


def plan(
    band_hz: Tuple[float, float],
    scenario: ScenarioLike = None,
    *,
    residual_deg: Optional[float] = None,
    residual_v: Optional[float] = None,
    distance_m: Optional[float] = None,
    max_velocity_m_per_s: Optional[float] = None,
    max_acceleration_m_per_s2: Optional[float] = None,
    max_jerk_m_per_s3: Optional[float] = None,
    damping: Optional[float] = None,
    band_samples: int = 64,
    max_duration_s: Optional[float] = None,
    verify: bool = True,
    overrides: Optional[Mapping[str, Any]] = None,
) -> MovePlan:
    """The CLI's ``plan`` for a constant band: the fastest rest-to-rest move whose residual
    rocking stays below ``residual_deg`` (or ``residual_v``, dimensionless) over ``band_hz``;
    limits default to the scenario's command keys, damping to the robot's; ``verify`` rides
    every move on the nonlinear model. Runs with the GIL released."""
    sc = _scenario(scenario, overrides or {})
    low, high = band_hz
    try:
        r = _core.plan_move(
            sc.text, list(sc.overrides), float(low), float(high), residual_deg, residual_v,
            distance_m, max_velocity_m_per_s, max_acceleration_m_per_s2, max_jerk_m_per_s3,
            damping, int(band_samples), max_duration_s, bool(verify),
        )
    except ValueError as exc:
        raise _wrap_error(sc, exc) from None
    opt = r.pop("optimum")
    source, candidate = opt.pop("source"), opt.pop("source_candidate")
    return MovePlan(
        optimum=PlannedMove(**opt),
        source=source,
        source_candidate=candidate,
        candidates=[PlannedMove(**c) for c in r.pop("candidates")],
        **r,
    )


# ---------------------------------------------------------------------------- coupled modes


@dataclass(frozen=True)
class ModesAtPosition:
    """The coupled modes with the robot at one position (physics.md §14, §15): frequencies
    (Hz, ascending) of each family with the robot's and the cable's participation (their
    kinetic-energy fractions of the mode, summing to 1), the rocking (roll) share of each mode
    (the fraction of a pure rocking motion in it; physics.md §17), the loaded pivot, the roll axis's
    slope, the roll inertia used, the roll frequency with the pivot held still and (one
    position only, else empty) the loaded cable's own frequencies."""

    at_x_m: float
    material_position_m: float
    pivot_x_m: float
    pivot_y_m: float
    axis_slope_deg: float
    roll_inertia_kg_m2: float
    roll_fixed_pivot_hz: float
    coupled_in_plane_hz: FloatArray
    in_plane_robot_participation: FloatArray
    in_plane_cable_participation: FloatArray
    in_plane_rocking_share: FloatArray
    coupled_out_of_plane_hz: FloatArray
    out_of_plane_robot_participation: FloatArray
    out_of_plane_cable_participation: FloatArray
    out_of_plane_rocking_share: FloatArray
    cable_alone_in_plane_hz: FloatArray
    cable_alone_out_of_plane_hz: FloatArray


@dataclass(frozen=True)
class CoupledModes:
    """The CLI's ``modes``: the conductor and robot, the rigid-path rocking frequency and the
    coupled modes at each position (one, or the map along the span)."""

    rocking_rigid_path_hz: float
    conductor: str
    mass_per_length_kg_per_m: float
    axial_stiffness_n: float
    span_m: float
    sag_m: float
    unstretched_length_m: float
    horizontal_tension_n: float
    segments: int
    robot_mass_kg: float
    rocking_moment_kg_m: float
    rocking_inertia_kg_m2: float
    roll_inertia_source: str
    position_source: str
    positions: List[ModesAtPosition]

    def to_pandas(self) -> "pd.DataFrame":
        """One row per position, the columns of ``cableride modes --along-span --out``."""
        import pandas as pd

        rows: List[Dict[str, float]] = []
        for p in self.positions:
            row: Dict[str, float] = {
                "x_m": p.at_x_m,
                "material_position_m": p.material_position_m,
                "pivot_y_m": p.pivot_y_m,
                "axis_slope_deg": p.axis_slope_deg,
                "roll_fixed_pivot_hz": p.roll_fixed_pivot_hz,
            }
            for family, f, r, c, share in (
                ("in_plane", p.coupled_in_plane_hz, p.in_plane_robot_participation,
                 p.in_plane_cable_participation, p.in_plane_rocking_share),
                ("out_of_plane", p.coupled_out_of_plane_hz, p.out_of_plane_robot_participation,
                 p.out_of_plane_cable_participation, p.out_of_plane_rocking_share),
            ):
                for k in range(len(f)):
                    row[f"{family}_{k + 1}_hz"] = float(f[k])
                    row[f"{family}_{k + 1}_robot"] = float(r[k])
                    row[f"{family}_{k + 1}_cable"] = float(c[k])
                    row[f"{family}_{k + 1}_rocking"] = float(share[k])
            rows.append(row)
        return pd.DataFrame(rows)


def _count_argument(name: str, value: Any) -> int:
    """``value`` as a non-negative int; ValueError naming ``name`` otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name} = {value!r} is not an integer")
    if value < 0:
        raise ValueError(f"{name} = {value} is outside [1, ∞)")
    return int(value)


def modes(
    scenario: ScenarioLike = None,
    *,
    at_x: Optional[float] = None,
    along_span: Optional[int] = None,
    count: int = 6,
    overrides: Optional[Mapping[str, Any]] = None,
) -> CoupledModes:
    """The CLI's ``modes``: the scenario's robot linearised on its loaded conductor
    (``cable.conductor``, ``cable.mass_per_length``, ``cable.axial_stiffness``,
    ``cable.segments`` default 100, ``robot.roll_inertia`` default derived) at ``at_x`` (m from
    the left support), at ``along_span`` positions k L/(N + 1), or where the ride starts;
    ``count`` modes of each family. Runs with the GIL released."""
    sc = _scenario(scenario, overrides or {})
    n = None if along_span is None else _count_argument("along_span", along_span)
    x = None if at_x is None else float(at_x)
    try:
        r = _core.coupled_modes(
            sc.text, list(sc.overrides), x, n, _count_argument("count", count)
        )
    except ValueError as exc:
        raise _wrap_error(sc, exc) from None
    positions = [ModesAtPosition(**p) for p in r.pop("positions")]
    return CoupledModes(positions=positions, **r)
