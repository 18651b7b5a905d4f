# Type hints of the compiled module popsim._popsim (src/python/). The user-facing functions,
# with their own hints and docstrings, are in popsim/commands.py, scenario.py and results.py.
from typing import Callable, Optional, Sequence

import numpy as np

__version__: str

class ScenarioError(ValueError):
    key: str
    file: Optional[str]
    line: Optional[int]
    reason: str

class RuntimeFailure(RuntimeError): ...

class Game:
    @staticmethod
    def from_callable(F: Callable[[np.ndarray], Sequence[float]], n: int,
                      jacobian: Optional[Callable[[np.ndarray], np.ndarray]] = None) -> "Game": ...
    @property
    def n(self) -> int: ...
    @property
    def kind(self) -> str: ...
    def payoff(self, x: Sequence[float]) -> np.ndarray: ...
    def jacobian(self, x: Sequence[float]) -> np.ndarray: ...

class ScenarioHandle:
    @staticmethod
    def from_file(path: str) -> "ScenarioHandle": ...
    @staticmethod
    def from_text(text: str, source: str, lines: bool) -> "ScenarioHandle": ...
    def copy(self) -> "ScenarioHandle": ...
    def set(self, key: str, toml_value: str) -> None: ...
    def set_game(self, game: Game) -> None: ...
    @property
    def game(self) -> Optional[Game]: ...
    def to_toml(self) -> str: ...
    @property
    def source(self) -> str: ...
    def name(self) -> str: ...

class PopulationNames:
    names: list[str]
    strategies: list[int]

class PathData:
    n: int
    populations: PopulationNames
    t: np.ndarray
    values: np.ndarray
    x: np.ndarray
    y: np.ndarray
    lambda_: np.ndarray
    names: list[str]
    derived: np.ndarray
    rate_updates: list[np.ndarray]
    equilibria: np.ndarray
    summary_json: str
    def csv(self) -> str: ...

class EnsembleData:
    t: np.ndarray
    quantities: list[str]
    populations: PopulationNames
    mean: np.ndarray
    sd: np.ndarray
    q05: np.ndarray
    q50: np.ndarray
    q95: np.ndarray
    replicates: int
    paths: Optional[np.ndarray]
    store_bytes: int
    events: Optional[int]
    summary_json: str
    def csv(self) -> str: ...

class ValidationData:
    N: np.ndarray
    replicates: np.ndarray
    sup_error_mean: np.ndarray
    sup_error_ci95: np.ndarray
    mean_path_error: np.ndarray
    sup_errors: np.ndarray
    slope: float
    errors_decrease: bool
    slope_in_range: bool
    passed: bool
    summary_json: str
    def csv(self) -> str: ...
    def populations_csv(self) -> str: ...

class SweepData:
    axes: list[tuple[str, list[str]]]
    points: list[tuple[dict[str, str], str]]
    ensembles: list[EnsembleData]
    events: int
    def csv(self) -> str: ...

class BenchData:
    name: str
    cases: list[dict]
    summary_json: str
    def csv(self) -> str: ...
    def markdown(self) -> str: ...
    def curves_csv(self) -> str: ...

Progress = Optional[Callable[[int, int], object]]

def check(scenario: ScenarioHandle) -> str: ...
def meanfield(scenario: ScenarioHandle) -> PathData: ...
def simulate(scenario: ScenarioHandle, seed: Optional[int] = None) -> PathData: ...
def ensemble(scenario: ScenarioHandle, replicates: Optional[int], threads: Optional[int],
             seed: Optional[int], keep_paths: bool, progress: Progress) -> EnsembleData: ...
def sweep(scenario: ScenarioHandle, axes: list[tuple[str, list[str]]], replicates: Optional[int],
          threads: Optional[int], seed: Optional[int], keep_paths: bool,
          progress: Progress) -> SweepData: ...
def validate(scenario: ScenarioHandle, N: Optional[list[int]], replicates: Optional[int],
             threads: Optional[int], seed: Optional[int], method: Optional[str],
             progress: Progress) -> ValidationData: ...
def tune_bench(path: str, threads: Optional[int]) -> BenchData: ...
def progress_line(label: str, done: int, total: int, elapsed_s: float, width: int) -> str: ...
