"""popsim for Python: population games with transit delays, on the same C++ engines as the
popsim program, with numpy results.

    import popsim
    s = popsim.Scenario.from_file("tools/scenarios/paper/fig1.toml")
    r = popsim.meanfield(s)                           # r.t, r.x (T x n), r.y, r.lambda_, ...
    e = popsim.ensemble(s.copy().set("agents.N", 10**4), replicates=32, keep_paths=True)
    popsim.plot.trajectory(r, e)

Scenarios: Scenario.from_file / from_toml / from_dict, .set(key, value), .to_toml(); a game
written in Python: Game.from_callable(F, n). Commands: check, meanfield, simulate, ensemble,
validate, sweep, tune_bench (help(popsim.ensemble), ...). Figures: popsim.plot. Errors:
ScenarioError (bad input, the command line's message), RuntimeFailure, and KeyboardInterrupt
on Ctrl-C, which stops a run within a fraction of a second.
"""
from ._popsim import Game, RuntimeFailure, ScenarioError, __version__
from .commands import check, ensemble, meanfield, simulate, sweep, tune_bench, validate
from .results import (BenchResult, EnsembleResult, MeanfieldResult, QuantityStatistics,
                      SimulationResult, SweepResult, Trajectory, ValidationResult)
from .scenario import Scenario
from . import plot

__all__ = ["BenchResult", "EnsembleResult", "Game", "MeanfieldResult", "QuantityStatistics",
           "RuntimeFailure", "Scenario", "ScenarioError", "SimulationResult", "SweepResult",
           "Trajectory", "ValidationResult", "check", "ensemble", "meanfield", "plot",
           "simulate", "sweep", "tune_bench", "validate", "__version__"]
