"""Figures from popsim's output files: the code behind tools/plot.py and tools/plot_tune_bench.py.

  readers     trajectory.csv, ensemble.csv, validation.csv, summary.json -> data objects
  figures     data objects -> matplotlib Figures (each docstring names the attributes it reads),
              and save
  style       sizes, colors and fonts; Style, the look of one figure
  cli         the command line of tools/plot.py (commands: what its commands do)
  tune_bench  the figure of a `popsim tune-bench` folder, and its command line
  sweep       sweep.csv -> a Sweep; a metric against a swept parameter, and a heat map over two

The names exported here load their module on first use, so that importing the package (as the
command line does before reading its arguments) imports neither numpy nor matplotlib.
"""
from importlib import import_module

_HOMES = {"PlotError": "errors", "Style": "style",
          "Trajectory": "readers", "Ensemble": "readers", "Validation": "readers",
          "load_trajectory": "readers", "load_ensemble": "readers", "load_validation": "readers",
          "trajectory_figure": "figures", "lambda_figure": "figures", "simplex_figure": "figures",
          "validation_figure": "figures", "save": "figures",
          "read_curves": "tune_bench", "tune_bench_figure": "tune_bench",
          "Sweep": "sweep", "load_sweep": "sweep", "sweep_lines_figure": "sweep",
          "sweep_map_figure": "sweep"}
__all__ = sorted(_HOMES)


def __getattr__(name):
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(f".{_HOMES[name]}", __name__), name)
    globals()[name] = value  # found directly from now on
    return value
