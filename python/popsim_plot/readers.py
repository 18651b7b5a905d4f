"""Reading popsim's output files (trajectory.csv, ensemble.csv, validation.csv, summary.json)
into the objects that the figures draw, with a clear PlotError for a missing or malformed file.

The figures read only the attributes of these objects (popsim_plot.figures lists which), so any
object with the same attributes, e.g. a result of a Python API that never wrote a file, draws
the same way. label, lambda_updates and slope are properties here because they come from the
optional summary.json and are checked only when a figure asks for them.
"""
import csv
import json
import math
import os

import numpy as np

from .errors import PlotError

TRAJECTORY_FILE, ENSEMBLE_FILE, VALIDATION_FILE, SUMMARY_FILE = (
    "trajectory.csv", "ensemble.csv", "validation.csv", "summary.json")
TRAJECTORY_HEADER = ("t,x1,...,xn,y1,...,yn,y,lambda,storage,dist_ne (or, for several "
                     "populations p, x.<p>.<i>, y.<p>.<i>, ..., lambda.<p>)")
ENSEMBLE_COLUMNS = ("t", "quantity", "mean", "sd", "q05", "q50", "q95")
VALIDATION_COLUMNS = ("N", "replicates", "sup_error_mean", "sup_error_ci95", "mean_path_error")


def read_table(path):
    """Header and rows of a CSV file; every row must have as many fields as the header."""
    try:
        with open(path, newline="", encoding="utf-8") as stream:
            rows = list(csv.reader(stream))
    except FileNotFoundError:
        raise PlotError(path, "file not found") from None
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise PlotError(path, f"cannot be read ({error})") from None
    while rows and not rows[-1]:  # trailing blank lines; any other blank line is an error
        rows.pop()
    if not rows:
        raise PlotError(path, "empty file, expected a header line")
    header = [name.strip() for name in rows[0]]
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise PlotError(path, f"line {line}: {len(row)} fields, the header has {len(header)}")
    return header, rows[1:]


def numeric_column(path, header, rows, name, required=True, lines=None):
    """The column `name` as floats; empty fields are NaN, allowed only when not `required`.
    `lines` are the rows' line numbers in the file (default: they follow the header)."""
    index = header.index(name)
    texts = [row[index] for row in rows]
    line = (lambda k: lines[k]) if lines is not None else (lambda k: k + 2)
    try:
        values = np.array(texts, dtype=float)  # fast; fails on empty fields and non-numbers
    except ValueError:
        values = np.array([parse_field(path, line(k), name, text)
                           for k, text in enumerate(texts)])
    if required and not np.all(np.isfinite(values)):
        k = int(np.argmin(np.isfinite(values)))
        what = f"'{texts[k].strip()}'" if texts[k].strip() else "empty"
        raise PlotError(path, f"line {line(k)}, column '{name}': {what}, expected a finite "
                        "number")
    return values


def parse_field(path, line, name, text):
    text = text.strip()
    try:
        return float(text) if text else math.nan
    except ValueError:
        raise PlotError(path, f"line {line}, column '{name}': '{text}' is not a number") from None


def strategy_count(header):
    """n such that x1..xn and y1..yn are all in `header` (0 if x1 is not)."""
    n = 0
    while f"x{n + 1}" in header:
        n += 1
    return n if all(f"y{i}" in header for i in range(1, n + 1)) else 0


def population_blocks(header):
    """[(name, n_p), ...] of the populations whose columns x.<p>.1..x.<p>.n_p and y.<p>.i are
    all in `header`, in the order of their x columns; [] when there are none."""
    blocks = []
    for name in header:
        parts = name.split(".")
        if len(parts) == 3 and parts[0] == "x" and parts[2] == "1":
            n = 1
            while f"x.{parts[1]}.{n + 1}" in header:
                n += 1
            if not all(f"y.{parts[1]}.{i}" in header for i in range(1, n + 1)):
                return []
            blocks.append((parts[1], n))
    return blocks


def share_columns(blocks, n, var):
    """The names of the x or y columns: x1..xn, or x.<p>.<i> block by block."""
    if not blocks:
        return [f"{var}{i}" for i in range(1, n + 1)]
    return [f"{var}.{p}.{i}" for p, size in blocks for i in range(1, size + 1)]


def check_times(path, t, lines=None):
    """Times increase from row to row (rows at `lines`, default: following the header)."""
    if len(t) == 0:
        raise PlotError(path, "no data rows after the header")
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0)) + 1
        line = lines[k] if lines is not None else k + 2
        raise PlotError(path, f"line {line}: the time is not after the one before")


class Trajectory:
    """One trajectory.csv (popsim meanfield or simulate, or ensemble/replicateK) and the
    summary.json beside it. Attributes: path; n, the number of strategies; t (T), the output
    times; x (T x n), the shares playing i; y_to (T x n), the shares in transit to i; lam (T),
    lambda at the output times (numpy arrays); summary (dict or None); label; lambda_updates."""

    def __init__(self, path):
        header, rows = read_table(path)
        self.populations = population_blocks(header)  # [(name, n_p)]; [] for one population
        n = strategy_count(header) or sum(size for _, size in self.populations)
        rates = [f"lambda.{p}" for p, _ in self.populations] or ["lambda"]
        if header[0] != "t" or n == 0 or any(r not in header for r in rates):
            hint = " (this is an ensemble.csv)" if header[:2] == ["t", "quantity"] else ""
            raise PlotError(path, f"unexpected header '{','.join(header)}'{hint}; expected "
                            f"'{TRAJECTORY_HEADER}'")
        self.path, self.n = path, n
        self.t = numeric_column(path, header, rows, "t")
        check_times(path, self.t)
        self.x, self.y_to = (
            np.column_stack([numeric_column(path, header, rows, name)
                             for name in share_columns(self.populations, n, var)])
            for var in "xy")
        self.lams = [numeric_column(path, header, rows, r) for r in rates]
        self.lam = self.lams[0]
        self.summary = read_summary(os.path.join(os.path.dirname(path), SUMMARY_FILE))

    @property
    def label(self):
        """What the line is: 'mean field', 'one run (N = ...)' (popsim simulate), 'replicate K'."""
        command = (self.summary or {}).get("command")
        if command == "simulate":
            agents = self.summary.get("N")
            return f"one run (N = {agents:,})" if isinstance(agents, int) else "one run"
        if command is not None:
            return "mean field" if command == "meanfield" else str(command)
        folder = os.path.basename(os.path.dirname(os.path.abspath(self.path)))
        if folder.startswith("replicate") and folder[len("replicate"):].isdigit():
            return f"replicate {folder[len('replicate'):]}"  # ensemble/replicateK, no summary
        return "trajectory"

    @property
    def lambda_updates(self):
        """The exact updates of lambda, [[t, lambda], ...] (K x 2) from summary.json, or None
        when the summary has none."""
        updates = (self.summary or {}).get("lambda_updates")
        if updates is None:
            return None
        where = os.path.join(os.path.dirname(self.path), SUMMARY_FILE)
        ok = isinstance(updates, list) and updates and all(
            isinstance(u, list) and len(u) == 2 and all(is_number(v) for v in u) for u in updates)
        if not ok:
            raise PlotError(where, "'lambda_updates' must be a non-empty list of [t, lambda]")
        return np.array(updates, dtype=float)


class Ensemble:
    """One ensemble.csv and the summary.json beside it. Attributes: path; n, the number of
    strategies; quantities, {name: {"t": ..., "mean": ..., "q05": ..., "q95": ...}} (numpy
    arrays) for x1..xn, y1..yn and lambda when present; summary (dict or None); label."""

    def __init__(self, path):
        header, rows = read_table(path)
        missing = [c for c in ENSEMBLE_COLUMNS if c not in header]
        if missing:
            raise PlotError(path, f"unexpected header '{','.join(header)}'; expected "
                            f"'{','.join(ENSEMBLE_COLUMNS)}'")
        index = header.index("quantity")
        lines = {}  # quantity -> the line numbers of its rows
        for line, row in enumerate(rows, start=2):
            lines.setdefault(row[index].strip(), []).append(line)
        self.path, self.quantities = path, {}
        self.populations = population_blocks(list(lines))
        self.n = strategy_count(list(lines)) or sum(size for _, size in self.populations)
        if self.n == 0:
            raise PlotError(path, "no rows for the quantities x1..xn and y1..yn (or x.<p>.<i> "
                            "and y.<p>.<i>)")
        shares = [q for v in "xy" for q in share_columns(self.populations, self.n, v)]
        rates = [f"lambda.{p}" for p, _ in self.populations] or ["lambda"]
        for name in (q for q in shares + rates if q in lines):  # the others are not drawn
            subset = [rows[line - 2] for line in lines[name]]
            self.quantities[name] = {
                c: numeric_column(path, header, subset, c, c == "t" or (c == "mean" and
                                                                        name in shares),
                                  lines[name]) for c in ("t", "mean", "q05", "q95")}
            check_times(path, self.quantities[name]["t"], lines[name])
        self.summary = read_summary(os.path.join(os.path.dirname(path), SUMMARY_FILE))

    @property
    def label(self):
        """'mean of R runs', or 'ensemble mean' when the summary does not say R."""
        replicates = (self.summary or {}).get("replicates")
        return f"mean of {replicates} runs" if isinstance(replicates, int) else "ensemble mean"


class PopulationView:
    """One population of a Trajectory or an Ensemble of several, with the attributes the
    figures read for one population: n, t, x, y_to, lam, lambda_updates, label, path, summary
    (trajectory), or n, quantities (x1..xn, y1..yn, lambda), label, path (ensemble)."""

    def __init__(self, source, k):
        name, size = source.populations[k]
        first = sum(s for _, s in source.populations[:k])
        self.name, self.n, self.path, self.summary = name, size, source.path, source.summary
        self.label = f"{source.label}, {name}"
        self.populations = []
        if isinstance(source, Trajectory):
            self.t = source.t
            self.x = source.x[:, first:first + size]
            self.y_to = source.y_to[:, first:first + size]
            self.lam = source.lams[k]
            updates = ((source.summary or {}).get("rate_updates") or {}).get(name)
            self.lambda_updates = np.array(updates, dtype=float) if updates else None
        else:
            self.quantities = {}
            for var in "xy":
                for i in range(1, size + 1):
                    stats = source.quantities.get(f"{var}.{name}.{i}")
                    if stats is not None:
                        self.quantities[f"{var}{i}"] = stats
            if f"lambda.{name}" in source.quantities:
                self.quantities["lambda"] = source.quantities[f"lambda.{name}"]


def by_population(source):
    """[(name, view)] of each population of `source` (a Trajectory or an Ensemble, or None),
    [(None, source)] when it has one population."""
    if source is None or not getattr(source, "populations", []):
        return [(None, source)]
    return [(name, PopulationView(source, k)) for k, (name, _) in enumerate(source.populations)]


class Validation:
    """One validation.csv and the summary.json beside it. Attributes: path; N, sup_error,
    ci95 (the half-width of its 95% confidence interval), path_error (NaN where empty): one
    value per N (numpy arrays); summary (dict or None); slope."""

    def __init__(self, path):
        header, rows = read_table(path)
        if [c for c in VALIDATION_COLUMNS if c not in header]:
            raise PlotError(path, f"unexpected header '{','.join(header)}'; expected "
                            f"'{','.join(VALIDATION_COLUMNS)}'")
        if not rows:
            raise PlotError(path, "no data rows after the header")
        self.path = path
        self.N = numeric_column(path, header, rows, "N")
        self.sup_error = numeric_column(path, header, rows, "sup_error_mean")
        self.ci95 = numeric_column(path, header, rows, "sup_error_ci95")
        if (self.ci95 < 0).any():
            line = int((self.ci95 < 0).argmax()) + 2
            raise PlotError(path, f"line {line}, column 'sup_error_ci95': a half-width, "
                            "expected >= 0")
        self.path_error = numeric_column(path, header, rows, "mean_path_error", required=False)
        for name, values in (("N", self.N), ("sup_error_mean", self.sup_error)):
            if (values <= 0).any():
                line = int((values <= 0).argmax()) + 2
                raise PlotError(path, f"line {line}, column '{name}': must be positive for "
                                "log-log axes")
        self.summary = read_summary(os.path.join(os.path.dirname(path), SUMMARY_FILE))

    @property
    def slope(self):
        """The slope of log error against log N that popsim validate fitted, or None."""
        slope = (self.summary or {}).get("slope")
        return slope if is_number(slope) else None


def read_summary(path):
    """summary.json as a dict, or None if there is none (it is optional for every figure)."""
    if not os.path.exists(path):
        return None
    try:
        with open(path, encoding="utf-8") as stream:
            summary = json.load(stream)
    except json.JSONDecodeError as error:
        raise PlotError(path, f"not valid JSON ({error.msg} at line {error.lineno})") from None
    except (OSError, UnicodeDecodeError) as error:
        raise PlotError(path, f"cannot be read ({error})") from None
    if not isinstance(summary, dict):
        raise PlotError(path, "expected a JSON object")
    return summary


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def input_file(source, name, what):
    """`source` itself if it is a file, else `source`/`name`; a clear error if it is missing."""
    path = os.path.join(source, name) if os.path.isdir(source) else source
    if not os.path.isfile(path):
        if os.path.isdir(source) or source.endswith(os.sep):
            raise PlotError(path, f"file not found (expected {what})")
        raise PlotError(path, "no such file or folder")
    return path


def load_trajectory(source):
    return Trajectory(input_file(source, TRAJECTORY_FILE, "the trajectory.csv of popsim "
                                 "meanfield or simulate"))


def load_ensemble(source):
    return Ensemble(input_file(source, ENSEMBLE_FILE, "the ensemble.csv of popsim ensemble"))


def load_validation(source):
    return Validation(input_file(source, VALIDATION_FILE,
                                 "the validation.csv of popsim validate"))

