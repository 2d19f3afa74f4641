"""Type stubs of telenano._telenano (the C++ library's bindings). SI units."""

import os
import pathlib
from types import ModuleType
from typing import Any, Callable, Mapping, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

_Path = Union[str, os.PathLike]
_Vec3 = tuple[float, float, float]
# An experiment configuration: a TOML file's path or a dict of its sections.
_Config = Union[_Path, Mapping[str, Any]]

__version__: str

class FormatError(ValueError):
    """A file whose content is damaged or not in the expected format."""

class Channel:
    """One channel of a scan: an immutable height map in frame S."""

    def __init__(
        self,
        data: npt.ArrayLike,
        xreal: float,
        yreal: float,
        title: str = "Height",
        z_unit: str = "m",
        xy_unit: str = "m",
        id: int = 0,
    ) -> None: ...
    @property
    def id(self) -> int: ...
    @property
    def title(self) -> str: ...
    @property
    def xres(self) -> int: ...
    @property
    def yres(self) -> int: ...
    @property
    def xreal(self) -> float: ...
    @property
    def yreal(self) -> float: ...
    @property
    def xoff(self) -> float: ...
    @property
    def yoff(self) -> float: ...
    @property
    def dx(self) -> float: ...
    @property
    def dy(self) -> float: ...
    @property
    def xy_unit(self) -> str: ...
    @property
    def z_unit(self) -> str: ...
    @property
    def metadata(self) -> dict[str, str]: ...
    @property
    def data(self) -> npt.NDArray[np.float32]:
        """Read-only (yres, xres) view of the samples, row 0 the top row."""
    @property
    def shape(self) -> tuple[int, int]: ...
    def z_range(self) -> tuple[float, float]: ...
    def fit_plane(self) -> tuple[float, float, float]: ...
    def level_plane(self) -> Channel: ...
    def flatten_lines(self, method: str = "median") -> Channel: ...
    def crop(self, col: int, row: int, width: int, height: int) -> Channel: ...
    def resample(self, xres: int, yres: int, interpolation: str = "bicubic") -> Channel: ...

class Scan:
    """A scan file's channels in file order."""

    def __init__(self, channels: Sequence[Channel], format: str = "python") -> None: ...
    @property
    def format(self) -> str: ...
    @property
    def channels(self) -> list[Channel]: ...
    def channel(self, id: int) -> Channel: ...
    def __len__(self) -> int: ...
    def __getitem__(self, index: int) -> Channel: ...

def read_scan(path: _Path) -> Scan: ...
@overload
def write_gsf(
    path: _Path, data: npt.ArrayLike, xreal: float, yreal: float, title: str = "", z_unit: str = "m"
) -> None: ...
@overload
def write_gsf(path: _Path, data: Channel) -> None: ...
def level(data: npt.ArrayLike, method: str = "plane") -> npt.NDArray[np.float32]: ...
def write_gwy(path: _Path, channels: Union[Scan, Channel, Sequence[Channel]]) -> None: ...
def contact_md(
    radius: float,
    youngs_modulus: float,
    poisson: float,
    work_of_adhesion: float,
    *,
    z0: Optional[float] = None,
    sigma0: Optional[float] = None,
    sample_youngs_modulus: Optional[float] = None,
    sample_poisson: Optional[float] = None,
) -> dict[str, float]: ...
def fit_adhesion(
    pull_off_force: float,
    jump_in_separation: float,
    *,
    radius: float,
    youngs_modulus: float,
    poisson: float,
    sample_youngs_modulus: Optional[float] = None,
    sample_poisson: Optional[float] = None,
) -> dict[str, float]: ...
def cantilever(
    length: float,
    width: float,
    thickness: float,
    tip_height: float,
    *,
    tilt_deg: float = 0.0,
    poisson: float = 0.27,
    kz: Optional[float] = None,
    youngs_modulus: Optional[float] = None,
    yield_strength: Optional[float] = None,
    density: Optional[float] = None,
    temperature: float = 298.15,
    sensitivity: float = 34.4e-9,
) -> dict[str, float]: ...
def experiment_names() -> list[str]: ...
def run_experiment(
    name: str,
    config: Optional[_Config] = None,
    out: Optional[_Path] = None,
    *,
    progress: Optional[Callable[[float], None]] = None,
) -> dict[str, object]: ...

class Recording:
    """A session file read back."""

    def __init__(self, path: _Path) -> None: ...
    @property
    def version(self) -> int: ...
    @property
    def sample_rate(self) -> float: ...
    @property
    def created_unix_ns(self) -> int: ...
    @property
    def description(self) -> str: ...
    @property
    def blocks(self) -> int: ...
    @property
    def file_bytes(self) -> int: ...
    @property
    def tail_bytes_dropped(self) -> int: ...
    @property
    def tail_reason(self) -> str: ...
    def __len__(self) -> int: ...
    def samples(self) -> dict[str, npt.NDArray[np.float64]]: ...
    @staticmethod
    def sample_units() -> dict[str, str]: ...
    def events(self) -> list[dict[str, object]]: ...
    def export_csv(self, out: _Path) -> pathlib.Path: ...
    def export_hdf5(self, out: _Path) -> None: ...

def read_recording(path: _Path) -> dict[str, npt.NDArray[np.float64]]: ...

class SimulatedAfm:
    """The simulated AFM over a surface in metres, stepped by hand."""

    def __init__(
        self,
        surface: Union[str, Channel] = "synthetic:tips",
        config: Optional[_Config] = None,
        seed: int = 1,
        *,
        start: Optional[_Vec3] = None,
        clearance: Optional[float] = None,
    ) -> None: ...
    @property
    def start(self) -> _Vec3: ...
    def command(self, x: float, y: float, z: float, hold: bool = False) -> None: ...
    def step(self, dt: float) -> None: ...
    def reading(self) -> dict[str, object]: ...
    def reset(self) -> None: ...
    def follow(self, setpoints: npt.ArrayLike, dt: float) -> dict[str, npt.NDArray[np.float64]]: ...
    @property
    def status(self) -> dict[str, object]: ...
    @property
    def truth(self) -> dict[str, object]: ...
    @property
    def kz(self) -> float: ...

def run(
    trajectory: Union[npt.ArrayLike, _Path],
    config: Optional[_Config] = None,
    *,
    surface: Optional[str] = None,
    out: Optional[_Path] = None,
    rate_hz: Optional[float] = None,
    seed: Optional[int] = None,
    position_scale: Optional[float] = None,
    force_scale: Optional[float] = None,
    clearance: Optional[float] = None,
    progress: Optional[Callable[[float], None]] = None,
) -> dict[str, npt.NDArray[np.float64]]: ...

def detect_objects(
    scan: Union[_Path, Channel],
    *,
    channel: Optional[int] = None,
    level: str = "plane",
    min_height: Optional[float] = None,
) -> dict[str, Any]: ...
def estimate_tip(
    scan: Union[_Path, Channel],
    *,
    channel: Optional[int] = None,
    tip_px: int = 21,
    threshold: Optional[float] = None,
    out: Optional[_Path] = None,
) -> dict[str, Any]: ...
def scan(
    surface: Union[_Path, Channel],
    out: Optional[_Path] = None,
    *,
    channel: Optional[int] = None,
    objects: Optional[_Path] = None,
    window: Optional[tuple[float, float, float, float]] = None,
    px: Union[int, tuple[int, int]] = 256,
    tip: Optional[_Path] = None,
    tip_radius: float = 10e-9,
    tip_half_angle: float = 20.0,
    mode: str = "contact",
    setpoint: float = 0.0,
    line_rate: float = 1.0,
    bandwidth: float = 0.0,
    proportional_gain: float = 0.2,
    sample_rate: float = 10e3,
    xy_bandwidth: float = 100.0,
    open_loop: bool = False,
    drift: Optional[_Vec3] = None,
    config: Optional[_Config] = None,
    seed: int = 1,
) -> dict[str, Any]: ...

class _ContactModule(ModuleType):
    @staticmethod
    def md(
        lam: float, load: Optional[float] = None, delta: Optional[float] = None, branch: Optional[str] = None
    ) -> dict[str, Union[float, str]]: ...
    @staticmethod
    def md_pull_off(lam: float) -> dict[str, float]: ...
    @staticmethod
    def force_curve(
        radius: float,
        youngs_modulus: float,
        poisson: float,
        work_of_adhesion: float,
        *,
        z0: Optional[float] = None,
        sigma0: Optional[float] = None,
        sample_youngs_modulus: Optional[float] = None,
        sample_poisson: Optional[float] = None,
        start: float = 2e-9,
        end: float = -1e-9,
        points: int = 2001,
    ) -> dict[str, object]: ...

contact: _ContactModule

def _time_read_scan(spec: str, repeats: int = 1) -> list[float]:
    """Benchmark helper (python/bench): seconds of each C++ load_surface(spec)."""
