"""The figures of a sweep (`popsim ensemble --sweep` or `popsim meanfield --sweep`): a metric of
sweep.csv against one swept parameter, one line per value of a second, and a heat map over two,
with the ensemble's 95% intervals. Reads DIR/sweep.csv only (docs/outputs.md, "Sweeps").

A metric is a column family of sweep.csv: the sweep metrics (transit_average, t_reach,
tail_amplitude, final_lambda) or a final quantity (x1_final, ..., y_final, dist_ne_final). An
ensemble sweep gives for each its mean and, as the interval, the 95% interval of the mean
(<metric>_ci95) or, for final quantities, which have no interval column, +-1 sd of the runs; a
mean-field sweep gives one value and no interval. t_reach is the horizon, a lower bound, where a
path never settled near the equilibrium: such points are drawn as open markers (a heat map cell
gets a '>').
"""
import math

import numpy as np

from . import figures
from .errors import PlotError
from .readers import input_file, numeric_column, read_table
from .style import STRATEGY_COLORS, Style

SWEEP_FILE = "sweep.csv"
METRICS = ("transit_average", "t_reach", "tail_amplitude", "final_lambda")
LABELS = {"transit_average": "time-averaged share in transit",
          "t_reach": "time to settle near the equilibrium",
          "tail_amplitude": "late oscillation of dist_ne (max - min)",
          "final_lambda": r"final revision rate $\lambda$"}


class Sweep:
    """One sweep.csv. Attributes: path; keys, the swept keys in order; values, {key: [the value
    of each point, as text]}; ensemble, True for an ensemble sweep (statistics over replicates),
    False for a mean-field sweep; metrics, the metric names it holds (METRICS first)."""

    def __init__(self, path):
        header, rows = read_table(path)
        if "folder" not in header:
            raise PlotError(path, f"unexpected header '{','.join(header)}'; expected the swept "
                            "keys, then folder, ... (the sweep.csv of popsim ensemble or "
                            "meanfield with --sweep)")
        if not rows:
            raise PlotError(path, "no points after the header")
        self.path = path
        self.keys = header[:header.index("folder")]
        if not self.keys:
            raise PlotError(path, "no swept key before the column 'folder'")
        self.ensemble = "replicates" in header
        self._header, self._rows = header, rows
        self.values = {key: [row[header.index(key)] for row in rows] for key in self.keys}
        after = header[header.index("folder") + 1:]
        if self.ensemble:  # <metric>_mean, _sd (finals) or _mean, _sd, _ci95 (metrics)
            names = [c[:-len("_mean")] for c in after if c.endswith("_mean")]
        else:  # one column per metric
            names = [c for c in after if c != "reached"]
        self.metrics = [m for m in METRICS if m in names] + [m for m in names if m not in METRICS]

    def _column(self, name, required=True):
        if name not in self._header:
            return None
        return numeric_column(self.path, self._header, self._rows, name, required=required)

    def statistic(self, metric):
        """(mean, interval, what the interval is, lower_bound) of `metric` at every point: numpy
        arrays (interval None for a mean-field sweep, NaN where undefined) and a text."""
        if metric not in self.metrics:
            raise PlotError(self.path, f"no metric '{metric}' (allowed: "
                            f"{', '.join(self.metrics)})")
        mean = self._column(f"{metric}_mean" if self.ensemble else metric, required=False)
        interval, what = None, None
        if self.ensemble:
            interval = self._column(f"{metric}_ci95", required=False)
            what = "95% interval of the mean"
            if interval is None:
                interval, what = self._column(f"{metric}_sd", required=False), "\u00b11 sd of runs"
        lower_bound = np.zeros(mean.shape, dtype=bool)
        if metric == "t_reach" and "reached" in self._header:
            reached = [row[self._header.index("reached")].strip() for row in self._rows]
            if self.ensemble:
                replicates = self._column("replicates")
                lower_bound = np.array([float(r) for r in reached]) < replicates
            else:
                lower_bound = np.array([r != "true" for r in reached])
        return mean, interval, what, lower_bound


def load_sweep(source):
    return Sweep(input_file(source, SWEEP_FILE, "the sweep.csv of popsim ensemble or meanfield "
                            "with --sweep"))


def parse_where(sweep, where):
    """--where KEY=VALUE texts as {key: value}, each key swept and each value one of its own."""
    fixed = {}
    for text in where or []:
        key, sep, value = text.partition("=")
        if not sep or key not in sweep.keys:
            raise PlotError(sweep.path, f"--where '{text}': expected KEY=VALUE with KEY one of "
                            f"the swept keys ({', '.join(sweep.keys)})")
        allowed = list(dict.fromkeys(sweep.values[key]))
        if value not in allowed:
            raise PlotError(sweep.path, f"--where '{text}': {key} has the values "
                            f"{', '.join(allowed)}")
        fixed[key] = value
    return fixed


def layout(sweep, x=None, lines=None, where=None):
    """(x_key, line_key, fixed): the swept key along x, the one with a line per value (None:
    one line) and {key: value} of --where; by default the first two keys that --where leaves
    free. Every other key must be fixed: a figure shows at most two."""
    fixed = parse_where(sweep, where)
    free = [k for k in sweep.keys if k not in fixed]
    for option, key in (("--x", x), ("--lines", lines)):
        if key is not None and key not in free:
            raise PlotError(sweep.path, f"{option} {key}: expected a swept key that --where "
                            f"leaves free ({', '.join(free) or 'none is'})")
    if x is not None and x == lines:
        raise PlotError(sweep.path, f"--x and --lines are both {x}")
    x_key = x or next(k for k in free if k != lines)
    rest = [k for k in free if k != x_key and k != lines]
    line_key = lines or (rest.pop(0) if rest else None)
    if rest:
        raise PlotError(sweep.path, f"{len(free)} swept keys vary but a figure shows two: fix "
                        f"{', '.join(rest)} with --where KEY=VALUE (e.g. --where "
                        f"{rest[0]}={sweep.values[rest[0]][0]})")
    return x_key, line_key, fixed


def selected(sweep, fixed):
    """The points (row indices) that match every --where value."""
    return [k for k in range(len(sweep.values[sweep.keys[0]]))
            if all(sweep.values[key][k] == value for key, value in fixed.items())]


def as_numbers(texts):
    """The values as floats when every one is a number, else None (a kind, a list)."""
    try:
        values = [float(t) for t in texts]
    except ValueError:
        return None
    return values if all(math.isfinite(v) for v in values) else None


def axis_positions(texts, scale):
    """Where the distinct values of a key sit on an axis, whether it is logarithmic and whether
    the values are categories: the numbers themselves when all are numbers, on a log axis when
    `scale` says so or, for "auto", when they are positive and more evenly spaced in log than
    linearly (0.01, 0.1, 1; two values a hundredfold apart); else 0, 1, 2, ... in file order."""
    distinct = list(dict.fromkeys(texts))
    numbers = as_numbers(distinct)
    if numbers is None:
        if scale == "log":
            raise PlotError("--x-axis", f"log needs numbers, the values are {', '.join(distinct)}")
        return {t: float(k) for k, t in enumerate(distinct)}, False, True
    positive = all(v > 0 for v in numbers)
    if scale == "log" and not positive:
        raise PlotError("--x-axis", "log needs positive values")
    log = scale == "log" or (scale == "auto" and positive and log_spaced(sorted(numbers)))
    return dict(zip(distinct, numbers)), log, False


def log_spaced(values):
    """Whether ascending positive values are more evenly spaced in log than linearly."""
    if len(values) < 3:
        return len(values) == 2 and values[1] / values[0] >= 100
    def unevenness(steps):
        return np.std(steps) / np.mean(steps) if np.mean(steps) > 0 else math.inf
    return unevenness(np.diff(np.log(values))) < unevenness(np.diff(values))


def metric_label(metric):
    if metric in LABELS:
        return LABELS[metric]
    return f"{metric[:-len('_final')]} at the horizon" if metric.endswith("_final") else metric


def sweep_lines_figure(sweep, metric, x_key, line_key=None, fixed=None, style=None,
                       x_axis="auto"):
    """`metric` against the values of `x_key`, one line per value of `line_key` (or one line),
    at the points matching `fixed` ({key: value}); error bars for the ensemble's intervals, open
    markers where t_reach is a lower bound. Reads sweep.path, keys, values, ensemble,
    statistic(metric)."""
    style = style or Style.of("sweep")
    mean, interval, what, lower = sweep.statistic(metric)
    points = selected(sweep, fixed or {})
    x_texts = [sweep.values[x_key][k] for k in points]
    where, log, categorical = axis_positions(x_texts, x_axis)
    groups = list(dict.fromkeys(sweep.values[line_key][k] for k in points)) if line_key else [None]
    fig = figures.new_figure(style)
    ax = fig.subplots()
    entries = []
    for g, group in enumerate(groups):
        members = [k for k in points if line_key is None or sweep.values[line_key][k] == group]
        members.sort(key=lambda k: where[sweep.values[x_key][k]])
        x = np.array([where[sweep.values[x_key][k]] for k in members])
        y = mean[members]
        color = STRATEGY_COLORS[g % len(STRATEGY_COLORS)] if line_key else "black"
        if interval is not None and np.any(np.isfinite(interval[members])):
            bars = np.where(np.isfinite(interval[members]), interval[members], 0.0)
            ax.errorbar(x, y, yerr=bars, color=color, linewidth=1.0, capsize=2.5,
                        elinewidth=0.8, fmt="none")
        ax.plot(x, y, color=color, linewidth=1.0)
        bound = lower[members]
        ax.plot(x[~bound], y[~bound], "o", color=color, markersize=3.5)
        ax.plot(x[bound], y[bound], "o", color=color, markersize=3.5, markerfacecolor="white")
        if line_key:
            entries.append((figures.handle(color=color, marker="o", markersize=3.5),
                            f"{line_key} = {group}"))
    notes = []
    if interval is not None and np.any(np.isfinite(interval[points])):
        notes.append((figures.handle(color="0.3", marker="|", markersize=6, linestyle="none"),
                      f"bars: {what}"))
    if np.any(lower[points]):
        notes.append((figures.handle(color="0.3", marker="o", markersize=3.5, linestyle="none",
                                     markerfacecolor="white"), "lower bound (not all settled)"))
    if log:
        ax.set_xscale("log")
    if categorical:
        ax.set_xticks(list(where.values()), list(where))
    ax.set_xlabel(x_key)
    ax.set_ylabel(metric_label(metric))
    figures.legends_above(ax, [entries, notes])
    return figures.finish(fig, style)


def sweep_map_figure(sweep, metric, x_key, y_key, fixed=None, style=None):
    """A heat map of `metric` over the values of `x_key` (columns) and `y_key` (rows), evenly
    spaced in the order of the file, at the points matching `fixed`; each cell says its mean and
    interval ('>' before a lower bound). Reads sweep.path, keys, values, ensemble,
    statistic(metric)."""
    style = style or Style.of("sweep_map")
    mean, interval, what, lower = sweep.statistic(metric)
    points = selected(sweep, fixed or {})
    columns = list(dict.fromkeys(sweep.values[x_key][k] for k in points))
    rows = list(dict.fromkeys(sweep.values[y_key][k] for k in points))
    grid = np.full((len(rows), len(columns)), np.nan)
    cells = {}
    for k in points:
        r, c = rows.index(sweep.values[y_key][k]), columns.index(sweep.values[x_key][k])
        grid[r, c] = mean[k]
        cells[(r, c)] = k
    fig = figures.new_figure(style)
    ax = fig.subplots()
    image = ax.pcolormesh(np.ma.masked_invalid(grid), cmap="viridis", shading="flat")
    bar = fig.colorbar(image, ax=ax)
    bar.set_label(metric_label(metric))
    if len(cells) <= 64:  # room for text in every cell
        low, high = np.nanmin(grid), np.nanmax(grid)
        for (r, c), k in cells.items():
            text = ("> " if lower[k] else "") + (f"{mean[k]:.3g}" if np.isfinite(mean[k]) else "")
            if interval is not None and np.isfinite(interval[k]) and np.isfinite(mean[k]):
                text += f"\n\u00b1{interval[k]:.2g}"
            light = high > low and (mean[k] - low) / (high - low) > 0.6
            ax.text(c + 0.5, r + 0.5, text, ha="center", va="center", fontsize=6,
                    color="black" if light else "white")
    crowded = sum(len(c) for c in columns) > 24  # labels that would run into each other
    ax.set_xticks(np.arange(len(columns)) + 0.5, columns, rotation=45 if crowded else 0,
                  ha="right" if crowded else "center")
    ax.set_yticks(np.arange(len(rows)) + 0.5, rows)
    ax.set_xlabel(x_key)
    ax.set_ylabel(y_key)
    if interval is not None and what:
        ax.set_title(f"mean \u00b1 {what}", fontsize=7)
    return figures.finish(fig, style)

