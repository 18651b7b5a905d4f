"""The figures of tools/plot.py drawn from result objects, with the same code
(python/popsim_plot/figures.py): each function returns a matplotlib Figure (shown inline in a
notebook); save(fig, path) writes it as tools/plot.py does.

  trajectory(result, ensemble)   x_i(t) and y_i(t): a path as solid lines, an ensemble as
                                 dashed means in shaded 5-95% bands (either may be None)
  lambda_(result, ensemble)      the revision rate lambda(t)
  simplex(result, replicate)     the path of the state in the simplex (n = 3)
  validation(result)             sup error against N, log-log, with an N^(-1/2) line

With several populations, trajectory, lambda_ and simplex draw one population, named by
population= (required then).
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


def _population(result: Any, population: Optional[str]) -> Optional[int]:
    """The index of `population` among the result's populations (None for one population)."""
    names = result.populations
    if len(names) == 1:
        if population is not None and population != names[0]:
            raise ValueError(f"the result has one population: population={population!r} does "
                             "not apply")
        return None
    if population not in names:
        raise ValueError(f"the result has several populations: choose one with population= "
                         f"(allowed: {', '.join(names)})")
    return names.index(population)


def _path(result: Optional[Trajectory], population: Optional[str] = None,
          label: Optional[str] = None):
    """A trajectory as the figures read it (popsim_plot.figures' module docstring)."""
    if result is None:
        return None
    if not isinstance(result, Trajectory):
        raise TypeError(f"expected a MeanfieldResult or SimulationResult, got "
                        f"{type(result).__name__}")
    if label is None:
        label = (f"one run (N = {result.N:,})" if isinstance(result, SimulationResult)
                 else "mean field")
    k = _population(result, population)
    path = result.summary.get("name", "result")
    if k is None:
        return SimpleNamespace(n=result.n, t=result.t, x=result.x, y_to=result.y,
                               lam=result.lambda_, lambda_updates=result.lambda_updates,
                               label=label, path=path)
    x, y = result.block(population)
    return SimpleNamespace(n=x.shape[1], t=result.t, x=x, y_to=y, lam=result.lambda_[:, k],
                           lambda_updates=result.rate_updates[k],
                           label=f"{label}, {population}", path=path)


def _ensemble(result: Optional[EnsembleResult], population: Optional[str] = None):
    if result is None:
        return None
    if not isinstance(result, EnsembleResult):
        raise TypeError(f"expected an EnsembleResult, got {type(result).__name__}")
    k = _population(result, population)
    n = result.n if k is None else result.strategies[k]
    own = "" if k is None else f".{population}"  # x.<p>.<i> with several populations
    quantities = {}
    for var in "xy":
        for i in range(1, n + 1):
            stats = result[f"{var}{own}.{i}" if own else f"{var}{i}"]
            quantities[f"{var}{i}"] = {"t": result.t, "mean": stats.mean, "q05": stats.q05,
                                       "q95": stats.q95}
    stats = result[f"lambda{own}"]
    quantities["lambda"] = {"t": result.t, "mean": stats.mean, "q05": stats.q05,
                            "q95": stats.q95}
    label = f"mean of {result.replicates} runs" + (f", {population}" if own else "")
    return SimpleNamespace(n=n, quantities=quantities, label=label,
                           path=result.summary.get("name", "ensemble"))


def trajectory(result: Optional[Trajectory] = None, ensemble: Optional[EnsembleResult] = None,
               *, style: Any = None, layout: str = "stacked", population: Optional[str] = None):
    """x_i(t) and y_i(t), as in the paper's figures: `result` (a MeanfieldResult or
    SimulationResult) as solid lines, `ensemble` as dashed means in 5-95% bands; layout
    "stacked" (x above y) or "side"; style a popsim_plot.Style."""
    return _figures().trajectory_figure(_path(result, population),
                                        _ensemble(ensemble, population),
                                        _style("trajectory", style, layout), layout)


def lambda_(result: Optional[Trajectory] = None, ensemble: Optional[EnsembleResult] = None,
            *, style: Any = None, population: Optional[str] = None):
    """The revision rate lambda(t): the path's steps with a dot at every update, the ensemble's
    mean and band."""
    return _figures().lambda_figure(_path(result, population), _ensemble(ensemble, population),
                                    _style("lambda", style))


def simplex(result: Optional[Trajectory] = None, replicate: Optional[Trajectory] = None, *,
            style: Any = None, shares: str = "ingame", population: Optional[str] = None):
    """The path of the state in the simplex (three strategies): `result` in black, `replicate`
    (e.g. simulate() with the ensemble's seed, its replicate 0) in purple; the point is
    x_i / sum x (shares "ingame") or x_i + y_i ("committed")."""
    return _figures().simplex_figure(_path(result, population), _path(replicate, population),
                                     _style("simplex", style), shares)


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
