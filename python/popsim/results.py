"""The results of popsim's functions: numpy arrays that are read-only views of the engines' own
buffers (no copies), the command's summary.json as a dict, the command's output file as text
(to_csv, the same bytes as the command line writes) and, with pandas installed, to_pandas()."""
from __future__ import annotations

import json
import math
from functools import cached_property
from typing import Any, Iterator, NamedTuple, Optional

import numpy as np


def _pandas():
    try:
        import pandas
    except ImportError:
        raise ImportError("to_pandas() needs pandas (Debian: python3-pandas, which tools/setup "
                          "installs)") from None
    return pandas


def _names(prefix: str, n: int) -> list:
    return [f"{prefix}{i}" for i in range(1, n + 1)]


def _take(result: Any, data: Any, names: Any) -> None:
    """Keeps the C++ data object and takes the annotated attributes from it once (each access
    of the data object's own attribute makes a new view)."""
    result._data = data
    for name in names:
        setattr(result, name, getattr(data, name))


class _Summarized:
    """A result with the summary.json of its command."""

    @cached_property
    def summary(self) -> dict:
        """The keys of the command's summary.json (docs/outputs.md); wall_s is this call's."""
        return json.loads(self._data.summary_json)


class Trajectory(_Summarized):
    """One path on the output grid t = k * time.output_step: the columns of trajectory.csv.

    t (T), x (T x n) the shares playing each strategy, y (T x n) the shares in transit to each,
    transit (T) their sum (the csv's y), lambda_ (T) the rate in force, storage (T) Smith's
    storage function (NaN for other protocols), dist_ne (T) the distance to the nearest Nash
    equilibrium (NaN when none is known); lambda_updates (K x 2) every change [t, lambda] from
    [0, lambda_0]; equilibria (E x n) the Nash equilibria the distance refers to.

    With several populations, x and y hold every population's block in order (n is the total;
    populations and strategies give the names and sizes, block(name) one population's x and y),
    lambda_ is T x P (one column per population), lambda_updates is the first population's and
    rate_updates every population's; column(name) reads any column of trajectory.csv by name
    (x.<p>.<i>, y.<p>, lambda.<p>, ...)."""

    n: int
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray

    def __init__(self, data: Any):
        _take(self, data, Trajectory.__annotations__)
        self.populations: list = list(data.populations.names)
        self.strategies: list = list(data.populations.strategies)
        self._derived = data.derived
        self._names = list(data.names)
        self.lambda_: np.ndarray = data.lambda_  # T, or T x P for several populations
        self.transit: np.ndarray = self.column("y")
        self.storage: np.ndarray = self.column("storage")
        self.dist_ne: np.ndarray = self.column("dist_ne")

    def column(self, name: str) -> np.ndarray:
        """The column of trajectory.csv called `name` (a view where one exists)."""
        try:
            k = self._names.index(name)
        except ValueError:
            raise KeyError(f"{name!r} is not a column (allowed: {', '.join(self._names)})") \
                from None
        if k < self.n:
            return self.x[:, k]
        if k < 2 * self.n:
            return self.y[:, k - self.n]
        return self._derived[:, k - 2 * self.n]

    def block(self, population: str) -> tuple:
        """(x, y) of one population, each T x n_p (views)."""
        if population not in self.populations:
            raise KeyError(f"{population!r} is not a population (allowed: "
                           f"{', '.join(self.populations)})")
        p = self.populations.index(population)
        first = sum(self.strategies[:p])
        last = first + self.strategies[p]
        return self.x[:, first:last], self.y[:, first:last]

    @cached_property
    def rate_updates(self) -> list:
        return self._data.rate_updates

    @property
    def lambda_updates(self) -> np.ndarray:
        return self.rate_updates[0]

    @cached_property
    def equilibria(self) -> np.ndarray:
        return self._data.equilibria

    @property
    def columns(self) -> list:
        """The header of trajectory.csv: t, x1..xn, y1..yn, y, lambda, storage, dist_ne (with
        several populations: t, x.<p>.<i>, y.<p>.<i>, y.<p>, y, lambda.<p>, storage, dist_ne)."""
        return ["t"] + self._names

    def to_pandas(self):
        """A DataFrame with one row per output time and the columns of trajectory.csv."""
        columns = [self.t[:, None], self.x, self.y, self._derived]
        return _pandas().DataFrame(np.hstack(columns), columns=self.columns)

    def to_csv(self) -> str:
        """trajectory.csv as the command line writes it (the same bytes)."""
        return self._data.csv()

    def __len__(self) -> int:
        return len(self.t)

    def __repr__(self) -> str:
        return (f"<popsim.{type(self).__name__}: {len(self)} rows, t = {self.t[0]:g}..."
                f"{self.t[-1]:g}, final x = {np.array2string(self.x[-1], precision=4)}>")


def _from_summary(key: str, doc: str) -> property:
    """A property reading one key of the summary."""
    return property(lambda self: self.summary[key], doc=doc)


class MeanfieldResult(Trajectory):
    """popsim.meanfield(): the mean field on the output grid (see Trajectory for the arrays);
    steps, the solver steps taken."""

    steps = _from_summary("steps", "solver steps accepted")


class SimulationResult(Trajectory):
    """popsim.simulate(): one run of N agents, replicate 0 of an ensemble with the same seed
    (see Trajectory for the arrays; x and y are counts over N); seed, N, method, events."""

    seed = _from_summary("seed", "the master seed: the run drew from the stream (seed, 0)")
    N = _from_summary("N", "the number of agents")
    method = _from_summary("method", "'exact' or 'tau-leap'")
    events = _from_summary("events", "switches plus arrivals (tau-leap: agents moved)")


class QuantityStatistics(NamedTuple):
    """One quantity's statistics over the replicates, one value per output time."""
    mean: np.ndarray
    sd: np.ndarray
    q05: np.ndarray
    q50: np.ndarray
    q95: np.ndarray


class EnsembleResult(_Summarized):
    """popsim.ensemble(): statistics over R replicates at every output time, the numbers of
    ensemble.csv. t (T); quantities, the names x1..xn, y1..yn, y, lambda, storage, dist_ne;
    mean, sd, q05, q50, q95, each T x Q (column k is quantities[k]; NaN where a quantity is
    undefined); result["x1"] gives one quantity's five columns. paths, with keep_paths=True:
    every replicate's x then y at every output time, R x T x 2n (a view of the engine's store;
    replicate r drew from the random stream (seed, r)), else None. With several populations the
    quantities are named as in trajectory.csv (x.<p>.<i>, ..., lambda.<p>), populations and
    strategies give the populations' names and sizes and n is their total."""

    t: np.ndarray
    quantities: list
    mean: np.ndarray
    sd: np.ndarray
    q05: np.ndarray
    q50: np.ndarray
    q95: np.ndarray
    paths: Optional[np.ndarray]
    replicates: int
    events: Optional[int]  # None for a point of a sweep

    def __init__(self, data: Any):
        _take(self, data, EnsembleResult.__annotations__)
        self.populations: list = list(data.populations.names)
        self.strategies: list = list(data.populations.strategies)
        self.n: int = sum(self.strategies)

    def __getitem__(self, quantity: str) -> QuantityStatistics:
        try:
            k = self.quantities.index(quantity)
        except ValueError:
            raise KeyError(f"{quantity!r} is not a quantity (allowed: "
                           f"{', '.join(self.quantities)})") from None
        return QuantityStatistics(*(a[:, k] for a in (self.mean, self.sd, self.q05, self.q50,
                                                      self.q95)))

    def replicate(self, r: int) -> tuple:
        """(x, y) of replicate r, each T x n (views of paths; needs keep_paths=True)."""
        if self.paths is None:
            raise ValueError("the paths were not kept: run ensemble(..., keep_paths=True)")
        return self.paths[r, :, :self.n], self.paths[r, :, self.n:]

    def to_pandas(self):
        """A DataFrame with the columns of ensemble.csv, t, quantity, mean, sd, q05, q50, q95:
        one row per output time and quantity, times in order, quantities in column order."""
        T, Q = self.mean.shape
        data = {"t": np.repeat(self.t, Q), "quantity": np.tile(np.array(self.quantities), T)}
        for name in QuantityStatistics._fields:
            data[name] = getattr(self, name).reshape(-1)
        return _pandas().DataFrame(data)

    def to_csv(self) -> str:
        """ensemble.csv as the command line writes it (the same bytes)."""
        return self._data.csv()

    def __repr__(self) -> str:
        kept = f", paths {self.paths.shape}" if self.paths is not None else ""
        return f"<popsim.EnsembleResult: {self.replicates} replicates, {len(self.t)} rows{kept}>"


# The metrics of a sweep point, in the order of sweep.csv's columns.
_SWEEP_METRICS = ("transit_average", "t_reach", "tail_amplitude", "final_lambda")


class ValidationResult(_Summarized):
    """popsim.validate(): the agents against the mean field, one entry per N (increasing): N,
    replicates, sup_error_mean, sup_error_ci95, mean_path_error (the columns of
    validation.csv); sup_errors (len(N) x R), every replicate's sup error; slope (of log error
    against log N), slope_ci (its 95% interval), slope_range, errors_decrease; verdict, "pass",
    "fail" or "inconclusive" (the command's exit status 0, 1 or 4), and passed (verdict is
    "pass")."""

    N: np.ndarray
    replicates: np.ndarray
    sup_error_mean: np.ndarray
    sup_error_ci95: np.ndarray
    mean_path_error: np.ndarray
    slope: float
    errors_decrease: bool
    passed: bool

    def __init__(self, data: Any):
        _take(self, data, ValidationResult.__annotations__)

    @cached_property
    def sup_errors(self) -> np.ndarray:
        return self._data.sup_errors

    @property
    def slope_range(self) -> tuple:
        return tuple(self.summary["slope_range"])

    @property
    def slope_ci(self) -> tuple:
        return tuple(self.summary["slope_ci"])

    @property
    def verdict(self) -> str:
        return self.summary["verdict"]

    def to_pandas(self):
        """A DataFrame with the columns of validation.csv, one row per N."""
        return _pandas().DataFrame({
            "N": self.N, "replicates": self.replicates, "sup_error_mean": self.sup_error_mean,
            "sup_error_ci95": self.sup_error_ci95, "mean_path_error": self.mean_path_error})

    def to_csv(self) -> str:
        """validation.csv as the command line writes it (the same bytes)."""
        return self._data.csv()

    def populations_csv(self) -> str:
        """validation_populations.csv (several populations; "" for one): each population's
        error per N, as the command line writes it."""
        return self._data.populations_csv()

    def __repr__(self) -> str:
        return (f"<popsim.ValidationResult: N = {list(self.N)}, slope {self.slope:.3f}, "
                f"{self.verdict}>")


class SweepResult:
    """popsim.sweep(): one EnsembleResult per point of the cartesian product of the swept
    values, first key outermost. points[k] is the dict {key: value} of point k (the values as
    given), ensembles[k] its ensemble, folders[k] the folder popsim ensemble --sweep would
    use; iterating gives (point, ensemble) pairs; events counts every replicate's events."""

    def __init__(self, data: Any, values: list):
        self._data = data
        self.keys: list = [key for key, _ in data.axes]
        self.points: list = values
        self.folders: list = [folder for _, folder in data.points]
        self.ensembles: list = [EnsembleResult(e) for e in data.ensembles]
        self.events: int = data.events

    def __len__(self) -> int:
        return len(self.ensembles)

    def __getitem__(self, k: int) -> EnsembleResult:
        return self.ensembles[k]

    def __iter__(self) -> Iterator[tuple]:
        return iter(zip(self.points, self.ensembles))

    def to_pandas(self):
        """A DataFrame with the columns of sweep.csv: the swept keys, folder, replicates, then
        <quantity>_final_mean and <quantity>_final_sd at the last output time, reached and the
        sweep metrics' <metric>_mean, _sd and _ci95 (docs/outputs.md, "Sweep metrics")."""
        rows = []
        for point, folder, e in zip(self.points, self.folders, self.ensembles):
            row = {key: point[key] for key in self.keys}
            row.update(folder=folder, replicates=e.replicates)
            for k, q in enumerate(e.quantities):
                row[f"{q}_final_mean"] = e.mean[-1, k]
                row[f"{q}_final_sd"] = e.sd[-1, k]
            metrics = e.summary["metrics"]
            row["reached"] = metrics["reached"]
            for name in _SWEEP_METRICS:
                for statistic in ("mean", "sd", "ci95"):
                    value = metrics[name][statistic]
                    row[f"{name}_{statistic}"] = math.nan if value is None else value
            rows.append(row)
        return _pandas().DataFrame(rows)

    def to_csv(self) -> str:
        """sweep.csv as popsim ensemble --sweep writes it (the same bytes for the same values)."""
        return self._data.csv()

    def __repr__(self) -> str:
        return f"<popsim.SweepResult: {len(self)} points over {', '.join(self.keys)}>"


class BenchResult(_Summarized):
    """popsim.tune_bench(): every policy of the bench on every game. cases, one dict per game
    and policy (game, policy, meanfield and agents: the metrics; meanfield_path and
    agents_path: t, distance, transit and lambda arrays; replicates_reached; decisions and
    decision_seconds, the predictive policy's own decisions in the mean field and their wall
    time, 0 for the other policies; the fixed-oracle is a case of its own); rows, the rows of
    tune_bench.csv as dicts; markdown, tune_bench.md; curves_csv(), curves.csv."""

    COLUMNS = ("game", "policy", "mode", "reached", "t_reach", "transit_integral",
               "final_lambda", "final_distance", "final_transit", "replicates_reached",
               "replicates")

    def __init__(self, data: Any):
        self._data = data
        self.name: str = data.name
        self.cases: list = data.cases

    @cached_property
    def rows(self) -> list:
        rows = []
        for c in self.cases:
            for mode in ("meanfield", "agents"):
                if c[mode] is None:
                    continue
                agents = mode == "agents"
                rows.append({"game": c["game"], "policy": c["policy"], "mode": mode, **c[mode],
                             "replicates_reached": c["replicates_reached"] if agents else None,
                             "replicates": c["replicates"] if agents else None})
        return rows

    @property
    def markdown(self) -> str:
        return self._data.markdown()

    def curves_csv(self) -> str:
        return self._data.curves_csv()

    def to_pandas(self):
        """A DataFrame with the rows and columns of tune_bench.csv."""
        return _pandas().DataFrame(self.rows, columns=list(self.COLUMNS))

    def to_csv(self) -> str:
        """tune_bench.csv as popsim tune-bench writes it (the same bytes)."""
        return self._data.csv()

    def __repr__(self) -> str:
        return f"<popsim.BenchResult {self.name}: {len(self.cases)} cases>"
