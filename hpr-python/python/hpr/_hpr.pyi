# Type stubs of the native module hpr._hpr, written by hand and checked against the module by
# `python -m mypy.stubtest hpr` (scripts/python-tests.sh).
import os
from collections.abc import Callable, Mapping, Sequence
from typing import Any, Literal, final, overload

import numpy
import numpy.typing

__version__: str

_Rows = Sequence[tuple[float, float]] | Sequence[Sequence[float]] | numpy.typing.NDArray[numpy.float64]
_Path = str | os.PathLike[str]

class HprError(ValueError): ...

def models() -> list[dict[str, Any]]: ...
def materials() -> list[dict[str, Any]]: ...
def solve(
    rocket: Rocket,
    environment: Environment,
    rail_length_m: float,
    *,
    value: float,
    target: str = "apogee_m",
    vary: str = "ballast_kg",
    ballast_position_m: float | None = None,
    bracket: tuple[float, float] | None = None,
    tolerance: float | None = None,
    max_flights: int = 40,
    inclination_deg: float = 90.0,
    heading_deg: float = 0.0,
    drag_table: DragTable | None = None,
    drag: Callable[[float, bool], float] | None = None,
) -> dict[str, Any]: ...

@final
class DragTable:
    def __new__(
        cls,
        power_off: _Rows,
        power_on: _Rows | None = None,
        reference_diameter_m: float | None = None,
    ) -> DragTable: ...
    @staticmethod
    def from_csv(
        power_off: _Path,
        power_on: _Path | None = None,
        reference_diameter_m: float | None = None,
        *,
        any_order: bool = False,
    ) -> DragTable: ...
    def cd0(self, mach: float, thrusting: bool = False) -> float: ...
    @property
    def has_power_on(self) -> bool: ...
    @property
    def reference_diameter_m(self) -> float | None: ...
    @property
    def power_off(self) -> list[tuple[float, float]]: ...
    @property
    def power_on(self) -> list[tuple[float, float]] | None: ...

@final
class Motor:
    @staticmethod
    def from_catalog(name: str, delay_s: float | None = None) -> Motor: ...
    @staticmethod
    def catalog_matches(name: str) -> list[dict[str, Any]]: ...
    @staticmethod
    def from_file(path: _Path, delay_s: float | None = None) -> Motor: ...
    @staticmethod
    def from_eng(text: str, delay_s: float | None = None) -> Motor: ...
    @staticmethod
    def from_rse(text: str, delay_s: float | None = None) -> Motor: ...
    @staticmethod
    def from_thrust_curve(
        times_s: Sequence[float] | numpy.typing.NDArray[numpy.float64],
        thrust_n: Sequence[float] | numpy.typing.NDArray[numpy.float64],
        *,
        propellant_kg: float,
        dry_kg: float,
        diameter_m: float,
        length_m: float,
        designation: str = "custom",
        manufacturer: str = "",
        delay_s: float | None = None,
        nozzle_exit_diameter_m: float | None = None,
    ) -> Motor: ...
    @staticmethod
    def from_thrust_file(
        path: _Path,
        *,
        propellant_kg: float,
        dry_kg: float,
        diameter_m: float,
        length_m: float,
        designation: str | None = None,
        manufacturer: str = "",
        delay_s: float | None = None,
        nozzle_exit_diameter_m: float | None = None,
    ) -> Motor: ...
    @staticmethod
    def hybrid(
        times_s: Sequence[float] | numpy.typing.NDArray[numpy.float64],
        thrust_n: Sequence[float] | numpy.typing.NDArray[numpy.float64],
        *,
        diameter_m: float,
        length_m: float,
        dry_kg: float,
        dry_cg_m: float,
        dry_inertia_axial_kg_m2: float = 0.0,
        dry_inertia_transverse_kg_m2: float = 0.0,
        tanks: Sequence[Mapping[str, Any]] = ...,
        grains: Sequence[Mapping[str, float]] = ...,
        designation: str = "custom",
        manufacturer: str = "",
        delay_s: float | None = None,
        nozzle_exit_diameter_m: float | None = None,
    ) -> Motor: ...
    @property
    def model(self) -> str: ...
    def state(self, time_s: float) -> dict[str, float]: ...
    @property
    def nozzle_exit_diameter_m(self) -> float | None: ...
    def with_delay(self, delay_s: float | None) -> Motor: ...
    @property
    def designation(self) -> str: ...
    @property
    def manufacturer(self) -> str: ...
    @property
    def diameter_m(self) -> float: ...
    @property
    def length_m(self) -> float: ...
    @property
    def delay_s(self) -> float | None: ...
    @property
    def delays_s(self) -> list[float]: ...
    @property
    def total_impulse_ns(self) -> float: ...
    @property
    def propellant_mass_kg(self) -> float: ...
    @property
    def total_mass_kg(self) -> float: ...
    @property
    def burn_time_s(self) -> float: ...
    @property
    def average_thrust_n(self) -> float: ...
    @property
    def impulse_class(self) -> str: ...
    def thrust_curve(self) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]: ...

_Array = numpy.typing.NDArray[numpy.float64]

@final
class Atmosphere:
    @staticmethod
    def from_file(
        path: _Path,
        latitude_deg: float | None = None,
        longitude_deg: float | None = None,
        time: str | None = None,
        ensemble_member: int | None = None,
    ) -> Atmosphere: ...
    @staticmethod
    def from_arrays(
        source: str | None = None, **columns: Sequence[float] | numpy.typing.NDArray[numpy.float64]
    ) -> Atmosphere: ...
    def air(self, height_m: float) -> dict[str, float]: ...
    def wind(self, height_m: float) -> tuple[float, float]: ...
    @property
    def levels(self) -> list[dict[str, float | None]]: ...
    @property
    def description(self) -> str: ...

@final
class Environment:
    def __new__(
        cls,
        latitude_deg: float,
        longitude_deg: float,
        elevation_m: float,
        wind_speed_m_s: float | None = None,
        wind_from_deg: float | None = None,
        gravity: str = "ellipsoidal",
        wind: Callable[[float], Sequence[float] | _Array] | None = None,
        *,
        wind_model: str | None = None,
        wind_parameters: dict[str, Any] | None = None,
        weather: _Path | None = None,
        time: str | None = None,
        ensemble_member: int | None = None,
        atmosphere: Atmosphere | Callable[[float], Mapping[str, float]] | None = None,
    ) -> Environment: ...
    @property
    def latitude_deg(self) -> float: ...
    @property
    def longitude_deg(self) -> float: ...
    @property
    def elevation_m(self) -> float: ...
    @property
    def gravity(self) -> str: ...
    @property
    def atmosphere(self) -> str: ...
    @property
    def wind_description(self) -> str: ...
    def air(self, height_m: float) -> dict[str, float]: ...

@final
class Rocket:
    def __new__(cls, name: str, diameter_m: float) -> Rocket: ...
    @staticmethod
    def from_file(
        path: _Path, configuration: str | None = None, recovery: bool = False, motor: Motor | None = None
    ) -> Rocket: ...
    @staticmethod
    def from_json(text: str) -> Rocket: ...
    def add_nose(
        self,
        shape: str,
        length_m: float,
        material: str,
        wall_m: float | None = None,
        parameter: float | None = None,
        shoulder_length_m: float | None = None,
        shoulder_wall_m: float | None = None,
        capped_shoulder: bool = False,
        name: str | None = None,
    ) -> None: ...
    def add_tube(
        self,
        length_m: float,
        wall_m: float,
        material: str,
        diameter_m: float | None = None,
        name: str | None = None,
    ) -> None: ...
    def add_transition(
        self,
        length_m: float,
        aft_diameter_m: float,
        wall_m: float,
        material: str,
        shape: str = "conical",
        parameter: float | None = None,
        solid: bool = False,
        name: str | None = None,
    ) -> None: ...
    def add_fins(
        self,
        count: int,
        *,
        root_chord_m: float,
        tip_chord_m: float,
        span_m: float,
        sweep_m: float,
        thickness_m: float,
        material: str = "birch_plywood",
        cross_section: str = "square",
        cant_deg: float = 0.0,
        position: str = "bottom",
        offset_m: float = 0.0,
        name: str | None = None,
    ) -> None: ...
    def add_free_form_fins(
        self,
        count: int,
        *,
        points_m: Sequence[tuple[float, float]] | Sequence[Sequence[float]] | numpy.typing.NDArray[numpy.float64],
        thickness_m: float,
        material: str = "birch_plywood",
        cross_section: str = "square",
        cant_deg: float = 0.0,
        position: str = "bottom",
        offset_m: float = 0.0,
        name: str | None = None,
    ) -> None: ...
    def add_motor_tube(
        self,
        length_m: float,
        inner_diameter_m: float,
        wall_m: float,
        material: str,
        overhang_m: float = 0.0,
        position: str = "bottom",
        offset_m: float = 0.0,
        name: str | None = None,
    ) -> None: ...
    def add_mass(
        self,
        mass_kg: float,
        position: str = "top",
        offset_m: float = 0.0,
        packed_length_m: float | None = None,
        packed_diameter_m: float | None = None,
        name: str | None = None,
    ) -> None: ...
    def add_launch_lug(
        self,
        length_m: float,
        outer_diameter_m: float,
        inner_diameter_m: float,
        material: str,
        position: str = "top",
        offset_m: float = 0.0,
    ) -> None: ...
    def add_rail_button(
        self,
        outer_diameter_m: float,
        height_m: float,
        mass_kg: float,
        position: str = "top",
        offset_m: float = 0.0,
    ) -> None: ...
    def set_motor(self, motor: Motor, *, ignition: str = "launch", ignition_delay_s: float = 0.0) -> None: ...
    def add_stage(self, name: str) -> int: ...
    def add_beside_stage(
        self, name: str, *, count: int, radial_m: float, forward_end_m: float, angle_deg: float = 0.0
    ) -> int: ...
    def separate(self, stage: str, *, at: str = "upper_ignition", delay_s: float = 0.0) -> None: ...
    @property
    def stages(self) -> list[dict[str, Any]]: ...
    def add_parachute(
        self,
        name: str,
        *,
        canopy: str | None = None,
        diameter_m: float | None = None,
        drag_coefficient: float | None = None,
        cd_s_m2: float | None = None,
        trigger: str = "apogee",
        altitude_m: float | None = None,
        time_s: float | None = None,
        motor: int = 0,
        lag_s: float = 0.0,
        released_by: int | None = None,
    ) -> int: ...
    def set_overrides(
        self,
        *,
        mass_kg: float | None = None,
        cg_m: float | None = None,
        inertia_axial_kg_m2: float | None = None,
        inertia_transverse_kg_m2: float | None = None,
    ) -> None: ...
    @property
    def overrides(self) -> dict[str, float | None]: ...
    def mass_properties(self, time_s: float = 0.0) -> dict[str, float]: ...
    def static_margin_cal(self, time_s: float = 0.0, mach: float = 0.3) -> float: ...
    def margin(self, time_s: float = 0.0, mach: float = 0.3) -> dict[str, float]: ...
    def cd0(self, mach: float, thrusting: bool = False) -> float: ...
    @property
    def dry_cg_m(self) -> float: ...
    def design_json(self) -> str: ...
    def draw(self, path: _Path | None = None) -> str: ...
    def _repr_svg_(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def diameter_m(self) -> float: ...
    @property
    def reference_diameter_m(self) -> float: ...
    @property
    def length_m(self) -> float: ...
    @property
    def configuration(self) -> str | None: ...
    @property
    def notes(self) -> list[str]: ...

@final
class Flight:
    def __new__(
        cls,
        rocket: Rocket,
        environment: Environment,
        rail_length_m: float,
        inclination_deg: float = 90.0,
        heading_deg: float = 0.0,
        interval_s: float | None = None,
        drag_table: DragTable | None = None,
        drag: Callable[[float, bool], float] | None = None,
        *,
        rail_exit: str = "aft_guide",
        equations: str = "hpr",
        descent: str = "terminal",
    ) -> Flight: ...
    @property
    def apogee_m(self) -> float: ...
    @property
    def apogee_time_s(self) -> float: ...
    @property
    def max_speed_m_s(self) -> float: ...
    @property
    def max_mach(self) -> float: ...
    @property
    def rail_exit_speed_m_s(self) -> float: ...
    @property
    def landing(self) -> dict[str, Any]: ...
    @property
    def summary(self) -> dict[str, Any]: ...
    @property
    def events(self) -> list[dict[str, Any]]: ...
    @property
    def envelope_flags(self) -> list[dict[str, Any]]: ...
    @property
    def issue_warnings(self) -> list[dict[str, Any]]: ...
    @property
    def notes(self) -> list[str]: ...
    @property
    def columns(self) -> list[str]: ...
    @property
    def column_units(self) -> list[tuple[str, str, str]]: ...
    @property
    def series(self) -> dict[str, _Array]: ...
    @property
    def bodies(self) -> list[dict[str, Any]]: ...
    def __getitem__(self, name: str, /) -> _Array: ...
    def __len__(self) -> int: ...
    def to_json(self) -> str: ...
    @staticmethod
    def from_json(text: str) -> Flight: ...
    @overload
    def plot(self, kind: str = "altitude_speed", path: _Path | None = None, backend: Literal["svg"] = "svg") -> str: ...
    @overload
    def plot(self, kind: str, path: _Path | None, backend: Literal["matplotlib"]) -> Any: ...
    @overload
    def plot(self, kind: str = "altitude_speed", path: _Path | None = None, *, backend: Literal["matplotlib"]) -> Any: ...
    def to_kml(self, path: _Path, name: str | None = None) -> None: ...
    def to_geojson(self, path: _Path) -> None: ...
    def geodetic_track(self) -> dict[str, _Array]: ...
    def to_pandas(self) -> Any: ...
    def compare(self, log: FlightLog) -> dict[str, Any]: ...

@final
class FlightLog:
    @staticmethod
    def from_csv(
        path: _Path,
        time_column: str = "time",
        altitude_column: str = "altitude",
        altitude_unit: str = "m",
    ) -> FlightLog: ...
    @property
    def times_s(self) -> _Array: ...
    @property
    def altitudes_m(self) -> _Array: ...
    @property
    def apogee_m(self) -> float: ...
    @property
    def apogee_time_s(self) -> float: ...
    @property
    def glitches(self) -> int: ...
    def __len__(self) -> int: ...

def fit_drag(
    rocket: Rocket,
    environment: Environment,
    log: FlightLog,
    rail_length_m: float,
    inclination_deg: float = 90.0,
    heading_deg: float = 0.0,
    drag_table: DragTable | None = None,
    *,
    mach: bool = False,
) -> dict[str, Any]: ...

@final
class MonteCarlo:
    def __new__(
        cls,
        rocket: Rocket,
        environment: Environment,
        rail_length_m: float,
        runs: int = 100,
        seed: int = 0,
        inclination_deg: float = 90.0,
        heading_deg: float = 0.0,
        drag_table: DragTable | None = None,
        drag: Callable[[float, bool], float] | None = None,
        mass_sd_fraction: float = 0.0,
        cg_sd_m: float = 0.0,
        drag_sd_fraction: float = 0.0,
        impulse_sd_fraction: float = 0.0,
        burn_time_sd_fraction: float = 0.0,
        delay_sd_s: float = 0.0,
        wind_sd_fraction: float = 0.0,
        wind_from_sd_deg: float = 0.0,
        inclination_sd_deg: float = 0.0,
        heading_sd_deg: float = 0.0,
        deployment_lag_sd_s: float = 0.0,
        ignition_delay_sd_s: float = 0.0,
        flights: tuple[int, int] | None = None,
        progress: bool = False,
    ) -> MonteCarlo: ...
    @property
    def runs(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def flown(self) -> int: ...
    @property
    def failed(self) -> int: ...
    @property
    def failures(self) -> list[dict[str, Any]]: ...
    @property
    def nominal(self) -> dict[str, Any]: ...
    @property
    def dispersion(self) -> dict[str, float]: ...
    @property
    def columns(self) -> list[str]: ...
    @property
    def landing_ellipses(self) -> dict[str, dict[str, float]] | None: ...
    @property
    def body_landing_ellipses(self) -> list[dict[str, Any]]: ...
    def landings_by_body(self) -> list[dict[str, Any]]: ...
    @property
    def apogee_spread(self) -> dict[str, float]: ...
    @property
    def landing_distance_spread(self) -> dict[str, float]: ...
    def sensitivity(self) -> dict[str, Any]: ...
    def flights_json(self) -> str: ...
    def join(self, slices: list[str]) -> MonteCarlo: ...
    def to_csv(self) -> str: ...
    @overload
    def plot(self, kind: str = "landing", path: _Path | None = None, backend: Literal["svg"] = "svg") -> str: ...
    @overload
    def plot(self, kind: str, path: _Path | None, backend: Literal["matplotlib"]) -> Any: ...
    @overload
    def plot(self, kind: str = "landing", path: _Path | None = None, *, backend: Literal["matplotlib"]) -> Any: ...
    def to_kml(self, path: _Path, name: str | None = None) -> None: ...
    def to_geojson(self, path: _Path) -> None: ...
    def to_pandas(self) -> Any: ...
    def __len__(self) -> int: ...
    def __getitem__(self, name: str, /) -> numpy.typing.NDArray[Any]: ...
