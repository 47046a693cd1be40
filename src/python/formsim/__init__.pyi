# Type stubs of the formsim package (src/python/formsim/__init__.py and the C++ core under it).
from collections.abc import Mapping
from os import PathLike
from typing import Any, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str
__git_revision__: str

Scalar = Union[bool, int, float, str]
SetValue = Union[Scalar, Sequence[Any]]

class ConfigError(ValueError):
    file: str
    line: int
    key: str
    message: str
    def __init__(self, text: str, file: str = ..., line: int = ..., key: str = ...,
                 message: Optional[str] = ...) -> None: ...

class Robot:
    name: str
    @property
    def truth(self) -> npt.NDArray[np.float64]: ...
    @property
    def estimate(self) -> npt.NDArray[np.float64]: ...
    @property
    def odometry(self) -> npt.NDArray[np.float64]: ...
    @property
    def command(self) -> npt.NDArray[np.float64]: ...
    @property
    def scan(self) -> Optional[npt.NDArray[np.float64]]: ...

class Simulation:
    robots: Mapping[str, Robot]
    def __init__(self, path: Union[str, PathLike[str], Mapping[str, Any]],
                 seed: Optional[int] = ..., set: Optional[Mapping[str, SetValue]] = ...,
                 name: Optional[str] = ...) -> None: ...
    def step(self, n: int = ...) -> int: ...
    def run(self) -> int: ...
    @property
    def tick(self) -> int: ...
    @property
    def time(self) -> float: ...
    @property
    def done(self) -> bool: ...
    @property
    def name(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def max_ticks(self) -> int: ...
    @property
    def names(self) -> list[str]: ...
    @property
    def scenario_yaml(self) -> str: ...
    def poses(self) -> npt.NDArray[np.float64]: ...
    def metrics(self) -> dict[str, dict[str, float]]: ...
    def hash(self) -> int: ...
    def save(self, path: Union[str, PathLike[str]], force: bool = ...) -> None: ...

# Results (formsim/_results.py): run and sweep files, sweeps, dict scenarios.
import pandas as pd

class FileError(ConfigError): ...

class RunFile:
    path: str
    formsim_version: str
    git_revision: str
    scenario_name: str
    scenario_file: str
    scenario: str
    end_reason: Optional[str]
    seed: Optional[int]
    dt: float
    ticks: int
    scene: Optional[dict[str, Any]]
    metrics: dict[str, dict[str, float]]
    robots: list[str]
    def __init__(self, path: Union[str, PathLike[str]]) -> None: ...
    def series_names(self) -> dict[str, list[str]]: ...
    def robot_attrs(self) -> dict[str, dict[str, Union[str, float]]]: ...
    def series(self, robot: str, name: str) -> npt.NDArray[Any]: ...
    @property
    def time(self) -> npt.NDArray[np.float64]: ...

class RunView:
    path: str
    index: int
    seed: int
    row: pd.Series
    metrics: dict[str, dict[str, float]]
    def series_names(self) -> dict[str, list[str]]: ...
    def robot_attrs(self) -> dict[str, dict[str, Union[str, float]]]: ...
    def series(self, robot: str, name: str) -> npt.NDArray[Any]: ...
    @property
    def time(self) -> npt.NDArray[np.float64]: ...
    @property
    def scene(self) -> Optional[dict[str, Any]]: ...
    @property
    def robots(self) -> list[str]: ...

class SweepFile:
    path: str
    formsim_version: str
    git_revision: str
    experiment: str
    experiment_hash: str
    experiment_file: str
    scenario: str
    run_count: int
    shard: str
    param_keys: list[str]
    metric_columns: list[str]
    with_series: list[int]
    runs: pd.DataFrame
    def __init__(self, path: Union[str, PathLike[str]]) -> None: ...
    def series(self, index: int) -> RunView: ...

def open(path: Union[str, PathLike[str]]) -> Union[RunFile, SweepFile]: ...
def sweep(experiment: Union[str, PathLike[str]], jobs: int = ...,
          output: Optional[Union[str, PathLike[str]]] = ..., series: bool = ...,
          resume: bool = ..., force: bool = ..., quiet: bool = ..., seeds: Optional[int] = ...,
          set: Optional[Mapping[str, SetValue]] = ...) -> pd.DataFrame: ...

# Controllers written in Python (formsim/_controller.py, src/python/controllers.cpp).
from typing import NoReturn
class ControllerError(RuntimeError): ...

class Random:
    def __init__(self, seed: int) -> None: ...
    def uniform(self, lo: float = 0.0, hi: float = 1.0) -> float: ...
    def normal(self, mean: float = 0.0, std: float = 1.0) -> float: ...
    def below(self, n: int) -> int: ...

class Message:
    topic: str
    sender: str
    sent_tick: int
    seq: int
    data: tuple[float, ...]

class Observation:
    tick: int
    time: float
    pose: tuple[float, float, float]
    x: float
    y: float
    theta: float
    inbox: list[Message]
    scan: Optional[npt.NDArray[np.float64]]
    scan_angle_min: float
    scan_angle_increment: float
    scan_range_max: float

def params(**declared: tuple[Any, str, Any, str]) -> dict[str, Any]: ...

class Controller:
    params: dict[str, Any]
    description: str
    needs_path: bool
    needs_leader: bool
    reads_laser: bool
    finished: bool
    ctx: Any
    random: Random
    def configure(self, ctx: Any) -> None: ...
    def reset(self, start: tuple[float, float, float]) -> None: ...
    def command(self, obs: Observation) -> tuple[float, float]: ...
    def param_error(self, name: str, message: str) -> NoReturn: ...
    def formation_goal(self) -> Optional[dict[str, Any]]: ...
    def send(self, topic: str, *data: float) -> None: ...

def register_controller(type: str, cls: type[Controller]) -> None: ...
