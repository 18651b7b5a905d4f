"""popsim's commands as functions: the same library calls as the command line's commands, with
the same seed the same numbers, returned as objects of numpy arrays instead of files.

Each runs the engines with the GIL released; Ctrl-C (KeyboardInterrupt) stops a run within a
fraction of a second and raises, leaving nothing half-done. Bad input raises ScenarioError with
the command line's message; a failure while running (a payoff map that gives NaN) raises
RuntimeFailure."""
from __future__ import annotations

import json
import os
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

from . import _popsim
from ._toml import sweep_value_text
from .progress import ProgressArgument, callback
from .results import (BenchResult, EnsembleResult, MeanfieldResult, SimulationResult,
                      SweepResult, ValidationResult)
from .scenario import PathLike, Scenario, as_scenario

ScenarioLike = Union[Scenario, PathLike]


_INT = (-2**31, 2**31 - 1)  # what the engines' counts take; their ranges are checked there
_SEED = (0, 2**64 - 1)


def _whole(name: str, value: Any, bounds: tuple = _INT) -> Optional[int]:
    """An optional whole-number argument (numpy integers too) within `bounds`."""
    if value is None:
        return None
    if isinstance(value, bool) or not hasattr(value, "__index__"):
        raise TypeError(f"{name} must be a whole number, got {value!r}")
    value = value.__index__()
    if not bounds[0] <= value <= bounds[1]:
        low = f"at least {bounds[0]}" if value < bounds[0] else f"at most {bounds[1]}"
        raise ValueError(f"{name} must be {low}, got {value}")
    return value


def _runs(replicates: Any, threads: Any, seed: Any) -> tuple:
    return (_whole("replicates", replicates), _whole("threads", threads),
            _whole("seed", seed, _SEED))


def check(scenario: ScenarioLike) -> dict:
    """The game analysis of `popsim check --json`, as a dict with its keys (docs/outputs.md):
    n, contractive, contractivity_eigenvalue, B, nash_equilibria, rho_max, rho_admissible,
    algorithm1 (M, d_max, B), notes, ... Checks every section of the scenario, as the command
    does, so that a scenario it accepts runs with every function."""
    return json.loads(_popsim.check(as_scenario(scenario)._handle))


def meanfield(scenario: ScenarioLike) -> MeanfieldResult:
    """The mean-field delay differential equation on the scenario's output grid, as `popsim
    meanfield` solves it: t, x, y, lambda_, storage, dist_ne, summary (MeanfieldResult)."""
    return MeanfieldResult(_popsim.meanfield(as_scenario(scenario)._handle))


def simulate(scenario: ScenarioLike, *, seed: Optional[int] = None) -> SimulationResult:
    """One run of N agents (agents.method: exact or tau-leap) drawing from the random stream
    (seed, 0), as `popsim simulate --seed S`: replicate 0 of an ensemble with that seed. seed
    overrides agents.seed."""
    seed = _whole("seed", seed, _SEED)
    return SimulationResult(_popsim.simulate(as_scenario(scenario)._handle, seed))


def ensemble(scenario: ScenarioLike, *, replicates: Optional[int] = None,
             threads: Optional[int] = None, seed: Optional[int] = None,
             keep_paths: bool = False, progress: ProgressArgument = False) -> EnsembleResult:
    """R replicates of the agents (R = replicates, default ensemble.replicates), replicate r
    drawing from the stream (seed, r), on `threads` threads (default: all cores; the results do
    not depend on it), as `popsim ensemble`: mean, sd, q05, q50, q95 of every quantity at every
    output time (EnsembleResult). keep_paths=True keeps every replicate's path as
    result.paths, R x T x 2n (x then y), a view of the engine's store: its size is
    R T 2n 8 bytes. progress: True draws a bar on stderr; a callable is called as
    progress(done, total) a few times a second and at the end."""
    return EnsembleResult(_popsim.ensemble(as_scenario(scenario)._handle,
                                           *_runs(replicates, threads, seed), bool(keep_paths),
                                           callback(progress, "ensemble")))


def sweep(scenario: ScenarioLike, axes: Mapping[str, Iterable[Any]], *,
          replicates: Optional[int] = None, threads: Optional[int] = None,
          seed: Optional[int] = None, keep_paths: bool = False,
          progress: ProgressArgument = False) -> SweepResult:
    """One ensemble per point of the cartesian product of `axes`, {key: [values]} (first key
    outermost, the last varying fastest), all on one pool of threads, as `popsim ensemble
    --sweep KEY=V1,V2 ...`: sweep(s, {"rate.lambda": [0.25, 0.5, 1.0]}). Every point shares
    the seed, so the points differ by their parameters alone (common random numbers). The
    other arguments are ensemble()'s."""
    if not isinstance(axes, Mapping) or not axes:
        raise TypeError("axes must be a non-empty dict {key: [values]}")
    pairs, values = [], []
    for key, given in axes.items():
        given = list(given.tolist() if hasattr(given, "tolist") else given)
        pairs.append((key, [sweep_value_text(v) for v in given]))
        values.append(given)
    data = _popsim.sweep(as_scenario(scenario)._handle, pairs, *_runs(replicates, threads, seed),
                         bool(keep_paths), callback(progress, "sweep"))
    points = [dict(zip(axes, combination)) for combination in _product(values)]
    return SweepResult(data, points)


def _product(values: list) -> list:
    """The cartesian product in sweep order (the last axis fastest)."""
    combinations = [()]
    for axis in values:
        combinations = [c + (v,) for c in combinations for v in axis]
    return combinations


def validate(scenario: ScenarioLike, *, N: Optional[Sequence[int]] = None,
             replicates: Optional[int] = None, threads: Optional[int] = None,
             seed: Optional[int] = None, method: Optional[str] = None,
             progress: ProgressArgument = False) -> ValidationResult:
    """The agents against the mean field, as `popsim validate`: for each N (default
    validate.N) R replicates (default validate.replicates), the sup over the output grid of
    ||x_N(t) - x(t)||, their mean and 95% interval, the mean path's error and the slope of log
    error against log N (passed: slope in [-0.65, -0.35] and errors decreasing). method
    overrides agents.method ("exact" or "tau-leap"); the rest as for ensemble()."""
    sizes = None if N is None else [_whole("N", n, (-2**63, 2**63 - 1)) for n in N]
    if method is not None and not isinstance(method, str):
        raise TypeError(f"method must be 'exact' or 'tau-leap', got {method!r}")
    return ValidationResult(_popsim.validate(as_scenario(scenario)._handle, sizes,
                                             *_runs(replicates, threads, seed), method,
                                             callback(progress, "validate")))


def tune_bench(bench: PathLike, *, threads: Optional[int] = None) -> BenchResult:
    """A tune-bench file (docs/tuning.md), as `popsim tune-bench`: every rate policy on every
    game, in the mean field and in ensembles of agents (BenchResult)."""
    return BenchResult(_popsim.tune_bench(os.fspath(bench), _whole("threads", threads)))
