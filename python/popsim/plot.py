"""The figures of tools/plot.py drawn from result objects, with the same code
(python/popsim_plot/figures.py): each function returns a matplotlib Figure (shown inline in a
notebook); save(fig, path) writes it as tools/plot.py does.

  trajectory(result, ensemble)   x_i(t) and y_i(t): a path as solid lines, an ensemble as
                                 dashed means in shaded 5-95% bands (either may be None)
  lambda_(result, ensemble)      the revision rate lambda(t)
  simplex(result, replicate)     the path of the state in the simplex (n = 3)
  validation(result)             sup error against N, log-log, with an N^(-1/2) line
"""
from __future__ import annotations

from types import SimpleNamespace
from typing import Any, Optional

from .results import EnsembleResult, SimulationResult, Trajectory, ValidationResult


def _figures():
    import matplotlib.pyplot  # noqa: F401  first, so that the caller's backend is kept
    from popsim_plot import figures
    return figures


def _style(figure: str, style: Any, layout: str = "stacked"):
    from popsim_plot import Style
    return style if style is not None else Style.of(figure, layout)


def _path(result: Optional[Trajectory], label: Optional[str] = None):
    """A trajectory as the figures read it (popsim_plot.figures' module docstring)."""
    if result is None:
        return None
    if not isinstance(result, Trajectory):
        raise TypeError(f"expected a MeanfieldResult or SimulationResult, got "
                        f"{type(result).__name__}")
    if label is None:
        label = (f"one run (N = {result.N:,})" if isinstance(result, SimulationResult)
                 else "mean field")
    return SimpleNamespace(n=result.n, t=result.t, x=result.x, y_to=result.y,
                           lam=result.lambda_, lambda_updates=result.lambda_updates,
                           label=label, path=result.summary.get("name", "result"))


def _ensemble(result: Optional[EnsembleResult]):
    if result is None:
        return None
    if not isinstance(result, EnsembleResult):
        raise TypeError(f"expected an EnsembleResult, got {type(result).__name__}")
    names = [f"{v}{i}" for v in "xy" for i in range(1, result.n + 1)] + ["lambda"]
    quantities = {}
    for name in names:
        stats = result[name]
        quantities[name] = {"t": result.t, "mean": stats.mean, "q05": stats.q05,
                            "q95": stats.q95}
    return SimpleNamespace(n=result.n, quantities=quantities,
                           label=f"mean of {result.replicates} runs",
                           path=result.summary.get("name", "ensemble"))


def trajectory(result: Optional[Trajectory] = None, ensemble: Optional[EnsembleResult] = None,
               *, style: Any = None, layout: str = "stacked"):
    """x_i(t) and y_i(t), as in the paper's figures: `result` (a MeanfieldResult or
    SimulationResult) as solid lines, `ensemble` as dashed means in 5-95% bands; layout
    "stacked" (x above y) or "side"; style a popsim_plot.Style."""
    return _figures().trajectory_figure(_path(result), _ensemble(ensemble),
                                        _style("trajectory", style, layout), layout)


def lambda_(result: Optional[Trajectory] = None, ensemble: Optional[EnsembleResult] = None,
            *, style: Any = None):
    """The revision rate lambda(t): the path's steps with a dot at every update, the ensemble's
    mean and band."""
    return _figures().lambda_figure(_path(result), _ensemble(ensemble), _style("lambda", style))


def simplex(result: Optional[Trajectory] = None, replicate: Optional[Trajectory] = None, *,
            style: Any = None, shares: str = "ingame"):
    """The path of the state in the simplex (three strategies): `result` in black, `replicate`
    (e.g. simulate() with the ensemble's seed, its replicate 0) in purple; the point is
    x_i / sum x (shares "ingame") or x_i + y_i ("committed")."""
    return _figures().simplex_figure(_path(result), _path(replicate), _style("simplex", style),
                                     shares)


def validation(result: ValidationResult, *, style: Any = None):
    """The sup error against N on log-log axes with its 95% intervals, the mean path's error
    and a line proportional to N^(-1/2)."""
    if not isinstance(result, ValidationResult):
        raise TypeError(f"expected a ValidationResult, got {type(result).__name__}")
    view = SimpleNamespace(N=result.N.astype(float), sup_error=result.sup_error_mean,
                           ci95=result.sup_error_ci95, path_error=result.mean_path_error,
                           slope=result.slope)
    return _figures().validation_figure(view, _style("validation", style))


def save(fig, path: str, format: Optional[str] = None, dpi: int = 300, quiet: bool = True):
    """Writes `fig` to `path` whole or not at all, in `format` (png, pdf or svg; default: the
    path's extension), as tools/plot.py does; then closes it."""
    import os
    fmt = format or os.path.splitext(path)[1].lstrip(".").lower() or "png"
    _figures().save(fig, path, fmt, dpi=dpi, quiet=quiet)
