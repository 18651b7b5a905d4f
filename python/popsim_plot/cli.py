#!/usr/bin/python3
"""Figures from popsim's output files (trajectory.csv, ensemble.csv, validation.csv, summary.json).

Reads nothing but those files, so any figure can be redrawn or restyled from the command line
without running popsim again. Figures are sized for a paper column (3.4 in wide, 8 pt fonts).

figures:
  trajectory   x_i(t) and y_i(t) panels (the paper's Figs. 1-3): the mean field (or one run)
               as solid lines, the ensemble mean as dashed lines in a shaded 5-95% band
  lambda       the revision rate lambda(t) of a tuned run, on a log axis when it changes
  simplex      the path of the population state in the simplex (n = 3): mean field and one
               replicate
  validation   sup error against N on log-log axes, 95% confidence intervals, N^(-1/2) line
The time axis is logarithmic for a tuned run (lambda changes) whose output times span two
decades or more, e.g. Algorithm 1 over a horizon of 10^4 (--time-axis overrides); lambda is
on a log axis whenever it changes. Strategy i has the same color in every figure.

inputs: what popsim writes (see INTERFACE.md). A `popsim run` folder DIR holds
  DIR/meanfield/   trajectory.csv, summary.json (lambda_updates: the exact update times)
  DIR/ensemble/    ensemble.csv, summary.json, replicate0/trajectory.csv (optional)
  DIR/validate/    validation.csv, summary.json (slope)
  DIR/simulate/    trajectory.csv, summary.json (optional)
and `run DIR` draws what is there into DIR/figures/. DIR may also be one command's folder.
FILE_OR_DIR is the file itself or the folder that holds it.

examples:
  tools/plot.py run out/paper-fig1                    # every figure the folder allows
  tools/plot.py run out/paper-fig1 --format pdf --out paper/figs
  tools/plot.py trajectory out/fig1/meanfield --ensemble out/fig1/ensemble --out fig1.svg
  tools/plot.py trajectory out/fig1/simulate/trajectory.csv --layout side
  tools/plot.py lambda out/fig3/meanfield --ensemble out/fig3/ensemble
  tools/plot.py simplex out/fig1/meanfield --replicate out/fig1/ensemble/replicate0
  tools/plot.py validation out/fig1/validate
  tools/plot.py run --help                            # the options of one figure

exit status: 0 figures written; 2 bad usage, or an input file missing or malformed.
"""
import argparse
import csv
import json
import math
import os
import sys
import tempfile

# Imported once the command line is understood (numpy) and the input read (matplotlib), so that
# --help and errors come quickly and a missing package is reported like any other error.
mpl = np = plt = None

FORMATS = ("png", "pdf", "svg")
# Okabe-Ito: distinguishable with the common color-vision deficiencies and in grayscale print.
STRATEGY_COLORS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
                   "#000000")
REPLICATE_COLOR = STRATEGY_COLORS[3]
COLUMN_WIDTH = 3.4  # inches: one column of a two-column paper
FONT_PT = 8
BAND_ALPHA = 0.22
DASHED = (0, (3, 2))  # the ensemble mean; three dashes fit a legend handle
TRAJECTORY_FILE, ENSEMBLE_FILE, VALIDATION_FILE, SUMMARY_FILE = (
    "trajectory.csv", "ensemble.csv", "validation.csv", "summary.json")
TRAJECTORY_HEADER = "t,x1,...,xn,y1,...,yn,y,lambda,storage,dist_ne"
ENSEMBLE_COLUMNS = ("t", "quantity", "mean", "sd", "q05", "q50", "q95")
VALIDATION_COLUMNS = ("N", "replicates", "sup_error_mean", "sup_error_ci95", "mean_path_error")


class PlotError(Exception):
    """A problem with an input or output path; reported as 'plot.py: error: PATH: MESSAGE'."""

    def __init__(self, path, message):
        super().__init__(f"{path}: {message}")


# ----------------------------------------------------------------------------------------------
# Reading popsim's files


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


def check_times(path, t, lines=None):
    """Times increase from row to row (rows at `lines`, default: following the header)."""
    if len(t) == 0:
        raise PlotError(path, "no data rows after the header")
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0)) + 1
        line = lines[k] if lines is not None else k + 2
        raise PlotError(path, f"line {line}: the time is not after the one before")


class Trajectory:
    """One trajectory.csv: t, x (T x n), y_to (T x n, in transit to i), lam, and its summary."""

    def __init__(self, path):
        header, rows = read_table(path)
        n = strategy_count(header)
        if header[0] != "t" or n == 0 or "lambda" not in header:
            hint = " (this is an ensemble.csv)" if header[:2] == ["t", "quantity"] else ""
            raise PlotError(path, f"unexpected header '{','.join(header)}'{hint}; expected "
                            f"'{TRAJECTORY_HEADER}'")
        self.path, self.n = path, n
        self.t = numeric_column(path, header, rows, "t")
        check_times(path, self.t)
        self.x = np.column_stack([numeric_column(path, header, rows, f"x{i}")
                                  for i in range(1, n + 1)])
        self.y_to = np.column_stack([numeric_column(path, header, rows, f"y{i}")
                                     for i in range(1, n + 1)])
        self.lam = numeric_column(path, header, rows, "lambda")
        self.summary = read_summary(os.path.join(os.path.dirname(path), SUMMARY_FILE))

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

    def lambda_updates(self):
        """[[t, lambda], ...] from summary.json, or None when the summary has none."""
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
    """One ensemble.csv: for each quantity, its times and statistics (mean, q05, q95, ...)."""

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
        self.n = strategy_count(list(lines))
        if self.n == 0:
            raise PlotError(path, "no rows for the quantities x1..xn and y1..yn")
        shares = [f"{v}{i}" for v in "xy" for i in range(1, self.n + 1)]
        for name in (q for q in shares + ["lambda"] if q in lines):  # the others are not drawn
            subset = [rows[line - 2] for line in lines[name]]
            self.quantities[name] = {
                c: numeric_column(path, header, subset, c, c == "t" or (c == "mean" and
                                                                        name in shares),
                                  lines[name]) for c in ("t", "mean", "q05", "q95")}
            check_times(path, self.quantities[name]["t"], lines[name])
        self.summary = read_summary(os.path.join(os.path.dirname(path), SUMMARY_FILE))

    def get(self, name):
        return self.quantities.get(name)

    def label(self):
        replicates = (self.summary or {}).get("replicates")
        return f"mean of {replicates} runs" if isinstance(replicates, int) else "ensemble mean"


class Validation:
    """validation.csv: one row per N, and the fitted slope from summary.json when present."""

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


# ----------------------------------------------------------------------------------------------
# Style shared by every figure


class Style:
    """What the command line says about the look: sizes, format, axes, title."""

    def __init__(self, args, width, height):
        self.width = args.width or width
        self.height = args.height or height
        self.dpi, self.time_axis, self.title = args.dpi, args.time_axis, args.title


def import_numpy():
    global np
    try:  # Debian's python3-numpy (tools/setup installs it)
        import numpy
    except ImportError:
        raise missing_module("numpy") from None
    np = numpy


def new_figure(style):
    """A figure of the style's size; matplotlib is imported on the first one, so that reading
    errors are reported without waiting for it."""
    global mpl, plt
    if plt is None:
        try:  # Debian's python3-matplotlib (tools/setup installs it)
            import matplotlib

            matplotlib.use("Agg")  # files only, no display
            import matplotlib.pyplot
        except ImportError:
            raise missing_module("matplotlib") from None
        mpl, plt = matplotlib, matplotlib.pyplot
        apply_style()
    return plt.figure(figsize=(style.width, style.height))


def missing_module(name):
    return PlotError(sys.executable, f"the Python module '{name}' is missing; tools/setup "
                     "installs it (python3-matplotlib, python3-numpy)")


def apply_style():
    plt.rcParams.update({
        "font.size": FONT_PT, "axes.labelsize": FONT_PT, "axes.titlesize": FONT_PT,
        "xtick.labelsize": FONT_PT, "ytick.labelsize": FONT_PT, "legend.fontsize": FONT_PT,
        "legend.frameon": False, "legend.handlelength": 2.0, "legend.columnspacing": 1.0,
        "legend.handletextpad": 0.4, "legend.borderaxespad": 0.1, "legend.borderpad": 0.2,
        "legend.labelspacing": 0.3, "lines.linewidth": 1.1,
        "axes.linewidth": 0.6, "xtick.major.width": 0.6, "ytick.major.width": 0.6,
        "xtick.minor.width": 0.5, "ytick.minor.width": 0.5, "axes.spines.top": False,
        "axes.spines.right": False, "mathtext.fontset": "dejavusans", "pdf.fonttype": 42,
        "svg.hashsalt": "popsim", "figure.constrained_layout.use": True,
    })


def strategy_color(i, n):
    if n <= len(STRATEGY_COLORS):
        return STRATEGY_COLORS[i]
    return plt.get_cmap("viridis")(i / (n - 1))


def strategy_label(i, n):
    return f"strategy {i + 1}" if n <= 3 else f"$i = {i + 1}$"


def handle(**style):
    """A legend handle: a line or marker drawn nowhere else."""
    return mpl.lines.Line2D([], [], **style)


def legends_above(ax, rows):
    """Legends stacked above `ax`, outside the data: one per row of (handle, label) entries,
    the first row on top; a row wider than the figure wraps onto more lines."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    room = 0.96 * fig.get_figwidth() * fig.dpi
    offset = 0.0  # points between the top of the axes and the next legend
    for row in reversed([row for row in rows if row]):
        handles, labels = zip(*row)
        for columns in range(len(row), 0, -1):
            lift = mpl.transforms.offset_copy(ax.transAxes, fig=fig, y=offset, units="points")
            legend = mpl.legend.Legend(ax, handles, labels, ncol=columns, loc="lower center",
                            bbox_to_anchor=(0.5, 1.0), bbox_transform=lift)
            if legend.get_window_extent(renderer).width <= room:
                break
        ax.add_artist(legend)
        legend.set_clip_on(False)  # add_artist clips to the axes; this legend lives outside
        offset += legend.get_window_extent(renderer).height * 72 / fig.dpi


def tuned(path_, ensemble):
    """Whether lambda(t) varies anywhere: the mark of a tuned run."""
    if path_ is not None and (len(rate_steps(path_)) > 1 or np.ptp(path_.lam) > 0):
        return True
    stats = ensemble.get("lambda") if ensemble is not None else None
    if stats is None:
        return False
    values = np.concatenate([stats[k] for k in ("mean", "q05", "q95")])
    values = values[np.isfinite(values)]
    return values.size > 0 and np.ptp(values) > 0


def log_time_wanted(times, choice, tuned_run):
    """--time-axis log|linear, or auto: log for a tuned run whose output times span two decades
    or more. A fixed rate keeps one time scale (the paper's Fig. 1: t = 0.1 .. 30 stays linear);
    a tuned one stretches it as lambda falls."""
    if choice != "auto":
        return choice == "log"
    positive = times[times > 0]
    return tuned_run and positive.size > 0 and positive.max() / positive.min() >= 100


def set_time_axis(ax, times, log, label=True, start=None):
    """Time limits: the data's, or from `start` (> 0) on a log axis."""
    if log:
        ax.set_xscale("log")
        ax.set_xlim(start or times[times > 0].min(), times.max())
    else:
        ax.set_xlim(times.min(), times.max())
    if label:
        ax.set_xlabel("time $t$")


def drawable(t, log):
    """Rows that a log time axis can show (t > 0); all rows on a linear one."""
    return t > 0 if log else np.ones(t.shape, dtype=bool)


def draw_statistics(ax, stats, color, log, band=True):
    """An ensemble quantity: the mean as a dashed line over its shaded 5-95% band."""
    keep = drawable(stats["t"], log) & np.isfinite(stats["mean"])
    t = stats["t"][keep]
    if band:
        low, high = stats["q05"][keep], stats["q95"][keep]
        ax.fill_between(t, low, high, color=color, alpha=BAND_ALPHA, linewidth=0)
    ax.plot(t, stats["mean"][keep], color=color, linestyle=DASHED, linewidth=1.0)


def style_entries(path_, ensemble, path_style="-"):
    """Legend entries that say which line is which source."""
    entries = []
    if path_ is not None:
        entries.append((handle(color="0.25", linestyle=path_style), path_.label()))
    if ensemble is not None:
        entries.append((handle(color="0.25", linestyle=DASHED, linewidth=1.0),
                        ensemble.label()))
        band = mpl.patches.Patch(color="0.25", alpha=BAND_ALPHA, linewidth=0)
        entries.append((band, "5\u201395% of runs"))
    return entries


def finish(fig, style):
    if style.title:
        fig.suptitle(style.title)
    return fig


# ----------------------------------------------------------------------------------------------
# The figures


def strategies_of(path_, ensemble):
    """n, checked to agree between the trajectory and the ensemble."""
    sources = [s for s in (path_, ensemble) if s is not None]
    if len({s.n for s in sources}) > 1:
        raise PlotError(ensemble.path, f"has {ensemble.n} strategies, {path_.path} has {path_.n}")
    return sources[0].n


def all_times(path_, ensemble):
    parts = [path_.t] if path_ is not None else []
    if ensemble is not None:
        parts += [stats["t"] for stats in ensemble.quantities.values()]
    return np.concatenate(parts)


def trajectory_figure(path_, ensemble, style, layout):
    """x_i(t) and y_i(t), as in the paper's Figs. 1-3."""
    n = strategies_of(path_, ensemble)
    times = all_times(path_, ensemble)
    log = log_time_wanted(times, style.time_axis, tuned(path_, ensemble))
    stacked = layout == "stacked"
    fig = new_figure(style)
    if stacked:
        axes = fig.subplots(2, 1, sharex=True)
        legend_ax = axes[0]
    else:  # a flat axes above both panels holds the legends, centred on the figure
        grid = fig.add_gridspec(2, 2, height_ratios=(0.001, 1))
        legend_ax = fig.add_subplot(grid[0, :])
        legend_ax.axis("off")
        axes = [fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])]
    for ax, var in zip(axes, "xy"):
        for i in range(n):
            color = strategy_color(i, n)
            if ensemble is not None:
                draw_statistics(ax, ensemble.get(f"{var}{i + 1}"), color, log)
            if path_ is not None:
                keep = drawable(path_.t, log)
                values = path_.x if var == "x" else path_.y_to
                ax.plot(path_.t[keep], values[keep, i], color=color)
        ax.set_ylabel(f"${var}_i(t)$")
        set_time_axis(ax, times, log, label=not stacked or var == "y")
    axes[1].set_ylim(bottom=0)  # shares in transit are >= 0; hides rounding noise like -1e-17
    strategies = [(handle(color=strategy_color(i, n)), strategy_label(i, n))
                  for i in range(n)]
    legends_above(legend_ax, [strategies, style_entries(path_, ensemble)])
    return finish(fig, style)


def rate_steps(path_):
    """lambda(t) of a trajectory as a step function: its update times and values."""
    updates = path_.lambda_updates()
    if updates is None:  # no summary: the changes seen on the output grid
        change = np.concatenate(([True], np.diff(path_.lam) != 0))
        updates = np.column_stack((path_.t[change], path_.lam[change]))
    return updates


def lambda_figure(path_, ensemble, style):
    """The revision rate lambda(t): mean field steps (dots at updates), ensemble mean and band."""
    stats = ensemble.get("lambda") if ensemble is not None else None
    if path_ is None and stats is None:
        raise PlotError(ensemble.path, "no rows for the quantity 'lambda'")
    times = all_times(path_, ensemble)
    log = log_time_wanted(times, style.time_axis, tuned(path_, ensemble))
    updates = rate_steps(path_) if path_ is not None else None
    start = None
    if log:  # from a decade below the first update or output time, so lambda_0 shows too
        moments = np.concatenate((times, updates[:, 0] if updates is not None else []))
        start = 10 ** math.floor(math.log10(moments[moments > 0].min()) + 1e-9)
    fig = new_figure(style)
    ax = fig.subplots()
    values = []
    if stats is not None:
        draw_statistics(ax, stats, "0.35", log)  # gray: lambda is no strategy's
        values.append(stats["mean"])
    if updates is not None:
        t = np.append(np.maximum(updates[:, 0], start or 0.0), times.max())
        lam = np.append(updates[:, 1], updates[-1, 1])  # lambda is constant on [t_k, t_k+1)
        ax.step(t, lam, where="post", color="black", linewidth=1.1)
        ax.plot(updates[1:, 0], updates[1:, 1], "o", color="black", markersize=2.5)
        values.append(lam)
    values = np.concatenate(values)
    values = values[np.isfinite(values)]
    if values.size and values.min() > 0 and np.ptp(values) > 0:
        ax.set_yscale("log")
    set_time_axis(ax, times, log, start=start)
    ax.set_ylabel(r"revision rate $\lambda(t)$")
    entries = style_entries(path_, ensemble)
    if path_ is not None:
        entries.insert(1, (handle(color="black", marker="o", markersize=2.5,
                                  linestyle="none"), "update"))
    legends_above(ax, [entries[:2], entries[2:]])
    return finish(fig, style)


def simplex_corners():
    """Where e_1, e_2, e_3 sit in the plane: an equilateral triangle, e_3 on top."""
    return np.array([[0.0, 0.0], [1.0, 0.0], [0.5, math.sqrt(3) / 2]])


def simplex_points(path_, shares):
    """Points of the plane for the rows of a trajectory (see --shares)."""
    z = path_.x + path_.y_to if shares == "committed" else path_.x
    total = z.sum(axis=1, keepdims=True)
    if np.any(total <= 0):
        line = int(np.argmax(total[:, 0] <= 0)) + 2
        raise PlotError(path_.path, f"line {line}: no agent in the game, the in-game shares "
                        "are undefined (try --shares committed)")
    return (z / total) @ simplex_corners()


def draw_simplex_frame(ax):
    """The triangle, grid lines at every 0.2 of each share, and the corners' names."""
    corners = simplex_corners()
    for level in (0.2, 0.4, 0.6, 0.8):
        for i in range(3):
            ends = [level * corners[i] + (1 - level) * corners[m] for m in range(3) if m != i]
            ax.plot(*zip(*ends), color="0.85", linewidth=0.5, zorder=0)
    ax.plot(*zip(*np.vstack([corners, corners[:1]])), color="0.3", linewidth=0.7, zorder=1)
    for i, (dy, va) in enumerate(((-0.035, "top"), (-0.035, "top"), (0.035, "bottom"))):
        ax.text(corners[i, 0], corners[i, 1] + dy, strategy_label(i, 3),
                color=strategy_color(i, 3), ha="center", va=va)
    ax.set_xlim(-0.13, 1.13)
    ax.set_ylim(-0.1, corners[2, 1] + 0.1)


def simplex_figure(path_, replicate, style, shares):
    """The path of the state in the simplex: mean field (black) and one replicate (purple, a
    color no strategy of the three has)."""
    for source in (path_, replicate):
        if source is not None and source.n != 3:
            raise PlotError(source.path, f"has {source.n} strategies; the simplex plot needs 3")
    fig = new_figure(style)
    ax = fig.subplots()
    ax.set_aspect("equal")
    ax.axis("off")
    draw_simplex_frame(ax)
    entries = []
    # The mean field first, the replicate over it: they often nearly coincide.
    for source, color, width in ((path_, "black", 1.1), (replicate, REPLICATE_COLOR, 0.7)):
        if source is None:
            continue
        points = simplex_points(source, shares)
        ax.plot(points[:, 0], points[:, 1], color=color, linewidth=width, zorder=2)
        ax.plot(*points[0], "o", color=color, markersize=3.5, zorder=3)
        ax.plot(*points[-1], "s", color=color, markersize=3.5, zorder=3)
        entries.append((handle(color=color, linewidth=width), source.label()))
    marks = [(handle(color="0.3", marker=m, linestyle="none", markersize=3.5), text)
             for m, text in (("o", "$t = 0$"), ("s", "end"))]
    legends_above(ax, [entries + marks])
    return finish(fig, style)


def validation_figure(validation, style):
    """Sup error against N, log-log, with 95% confidence intervals and an N^(-1/2) line."""
    fig = new_figure(style)
    ax = fig.subplots()
    N, error, ci = validation.N, validation.sup_error, validation.ci95
    # A lower end of the interval at or below 0 cannot be drawn on a log axis: stop just above.
    below = np.minimum(ci, error * (1 - 1e-3))
    slope = (validation.summary or {}).get("slope")
    if not is_number(slope) and len(N) >= 2:
        slope = float(np.polyfit(np.log(N), np.log(error), 1)[0])
    fit = f" (slope {slope:.2f})".replace("-", "\u2212") if is_number(slope) else ""
    sup = ax.errorbar(N, error, yerr=(below, ci), fmt="o-", color=STRATEGY_COLORS[0],
                      markersize=3.5, capsize=2.5, elinewidth=0.8)
    entries = [(sup, f"sup error, 95% CI{fit}")]
    if np.all(np.isfinite(validation.path_error)):
        line, = ax.plot(N, validation.path_error, "s--", color=STRATEGY_COLORS[1],
                        markersize=3.5, markerfacecolor="none", linewidth=0.9)
        entries.append((line, "mean path error"))
    scale = math.exp(np.mean(np.log(error) + 0.5 * np.log(N)))  # the best fit of C N^(-1/2)
    grid = np.geomspace(N.min() / 1.6, N.max() * 1.6, 50)
    line, = ax.plot(grid, scale / np.sqrt(grid), color="0.45", linestyle=":", linewidth=1.0)
    entries.append((line, r"$\propto N^{-1/2}$"))
    ax.set_xscale("log")
    ax.set_yscale("log")
    if error.max() / error.min() < 100:  # few decades: label 1, 2, 5 of each, as decimals
        ax.yaxis.set_major_locator(mpl.ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
        ax.yaxis.set_major_formatter(mpl.ticker.FuncFormatter(lambda value, _: f"{value:g}"))
        ax.yaxis.set_minor_formatter(mpl.ticker.NullFormatter())
    ax.set_xlim(grid[0], grid[-1])
    ax.set_xlabel("number of agents $N$")
    ax.set_ylabel("distance to the mean field")
    legends_above(ax, [entries[:1], entries[1:]])
    return finish(fig, style)


# ----------------------------------------------------------------------------------------------
# Writing figures


def save(fig, path, fmt, style, quiet):
    """Writes the figure whole or not at all (a temporary file renamed into place)."""
    folder = os.path.dirname(os.path.abspath(path))
    metadata = {"png": {"Software": None}, "pdf": {"CreationDate": None, "Producer": None},
                "svg": {"Date": None}}[fmt]  # no dates or versions: the same input, same bytes
    temporary = None
    try:
        os.makedirs(folder, exist_ok=True)
        descriptor, temporary = tempfile.mkstemp(prefix=".plot-", suffix=f".{fmt}", dir=folder)
        os.close(descriptor)
        fig.savefig(temporary, format=fmt, dpi=style.dpi, metadata=metadata)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)  # mkstemp makes it private
        os.replace(temporary, path)
    except OSError as error:
        if temporary and os.path.exists(temporary):
            os.remove(temporary)
        raise PlotError(path, f"cannot be written ({error.strerror or error})") from None
    finally:
        plt.close(fig)
    if not quiet:
        print(f"wrote {path}")


def output_path(out, default_folder, figure, fmt):
    """--out FILE (its extension, if any, decides the format) or FOLDER/FIGURE.FMT."""
    if out is None:
        return os.path.join(default_folder, f"{figure}.{fmt or 'png'}"), fmt or "png"
    extension = os.path.splitext(out)[1].lower().lstrip(".")
    if extension in FORMATS:
        if fmt and fmt != extension:
            raise PlotError(out, f"the extension says {extension}, --format says {fmt}")
        return out, extension
    if extension:
        raise PlotError(out, f"unknown figure format '.{extension}' (allowed: "
                        f"{', '.join(FORMATS)})")
    return f"{out}.{fmt or 'png'}", fmt or "png"


# ----------------------------------------------------------------------------------------------
# Commands


FIGURE_SIZES = {"trajectory": (COLUMN_WIDTH, 4.0), "trajectory-side": (7.0, 2.4),
                "lambda": (COLUMN_WIDTH, 2.4), "simplex": (COLUMN_WIDTH, 3.1),
                "validation": (COLUMN_WIDTH, 2.6)}


def style_for(args, figure):
    side = figure == "trajectory" and args.layout == "side"
    return Style(args, *FIGURE_SIZES["trajectory-side" if side else figure])


def write_figure(args, figure, path, fmt, draw):
    """Draws the figure (draw(style) -> Figure) in the style the command line asks for."""
    style = style_for(args, figure)
    save(draw(style), path, fmt, style, args.quiet)


def optional(loader, source):
    return loader(source) if source is not None else None


def home_of(*sources):
    """The folder of the first given input: where a figure goes by default."""
    first = next(s for s in sources if s is not None)
    return os.path.dirname(first.path)


def command_trajectory(args):
    path_ = optional(load_trajectory, args.source)
    ensemble = optional(load_ensemble, args.ensemble)
    out, fmt = output_path(args.out, home_of(path_, ensemble), "trajectory", args.format)
    write_figure(args, "trajectory", out, fmt,
                 lambda style: trajectory_figure(path_, ensemble, style, args.layout))


def command_lambda(args):
    path_ = optional(load_trajectory, args.source)
    ensemble = optional(load_ensemble, args.ensemble)
    out, fmt = output_path(args.out, home_of(path_, ensemble), "lambda", args.format)
    write_figure(args, "lambda", out, fmt, lambda style: lambda_figure(path_, ensemble, style))


def command_simplex(args):
    path_ = optional(load_trajectory, args.source)
    replicate = optional(load_trajectory, args.replicate)
    out, fmt = output_path(args.out, home_of(path_, replicate), "simplex", args.format)
    write_figure(args, "simplex", out, fmt,
                 lambda style: simplex_figure(path_, replicate, style, args.shares))


def command_validation(args):
    validation = load_validation(args.source)
    out, fmt = output_path(args.out, os.path.dirname(validation.path), "validation", args.format)
    write_figure(args, "validation", out, fmt,
                 lambda style: validation_figure(validation, style))


RUN_PARTS = (("meanfield", TRAJECTORY_FILE), ("simulate", TRAJECTORY_FILE),
             ("ensemble", ENSEMBLE_FILE), ("validate", VALIDATION_FILE))


def run_inputs(folder):
    """The output files in a `popsim run` folder (meanfield/, ensemble/, ...), or in the folder
    of a single command; every part that is there must be complete."""
    if not os.path.isdir(folder):
        raise PlotError(folder, "no such folder")
    found = {}
    for part, name in RUN_PARTS:
        if os.path.isdir(os.path.join(folder, part)):
            found[part] = input_file(os.path.join(folder, part), name,
                                     f"the {name} of popsim {part}")
    if not found:  # a single command's folder, e.g. out/NAME/meanfield
        summary = read_summary(os.path.join(folder, SUMMARY_FILE)) or {}
        for part, name in RUN_PARTS:
            if os.path.isfile(os.path.join(folder, name)) and part not in found:
                kind = summary.get("command") if name == TRAJECTORY_FILE else part
                found["simulate" if kind == "simulate" else part] = os.path.join(folder, name)
                break
    if not found:
        raise PlotError(folder, "no popsim output here: expected the folders meanfield/, "
                        "ensemble/, validate/ (or simulate/) that popsim run writes, or a "
                        f"{TRAJECTORY_FILE}, {ENSEMBLE_FILE} or {VALIDATION_FILE}")
    return found


def command_run(args):
    """Every figure the folder's contents allow, into FIGDIR (default DIR/figures)."""
    found = run_inputs(args.folder)
    figures = args.out or os.path.join(args.folder, "figures")
    if os.path.splitext(figures)[1].lower().lstrip(".") in FORMATS:
        raise PlotError(figures, "--out of 'run' is a folder for all figures, not a file")
    fmt = args.format or "png"
    path_ = optional(Trajectory, found.get("meanfield") or found.get("simulate"))
    ensemble = optional(Ensemble, found.get("ensemble"))
    replicate = find_replicate(found, path_)
    validation = optional(Validation, found.get("validate"))  # all read before any is drawn

    def write(figure, draw):
        write_figure(args, figure, os.path.join(figures, f"{figure}.{fmt}"), fmt, draw)

    def skip(figure, why):
        if not args.quiet:
            print(f"skipped {figure}: {why}")

    if path_ is not None or ensemble is not None:
        write("trajectory", lambda style: trajectory_figure(path_, ensemble, style, args.layout))
        if tuned(path_, ensemble):
            write("lambda", lambda style: lambda_figure(path_, ensemble, style))
        else:
            skip("lambda", "the revision rate never changes")
    shown = [s for s in (path_, replicate) if s is not None]
    if shown and shown[0].n == 3:
        write("simplex", lambda style: simplex_figure(path_, replicate, style, args.shares))
    elif shown:
        skip("simplex", f"{shown[0].n} strategies, the simplex plot needs 3")
    if validation is not None:
        write("validation", lambda style: validation_figure(validation, style))


def find_replicate(found, path_):
    """One stochastic run for the simplex: ensemble/replicate0, else simulate/ beside meanfield/."""
    if "ensemble" in found:
        candidate = os.path.join(os.path.dirname(found["ensemble"]), "replicate0", TRAJECTORY_FILE)
        if os.path.isfile(candidate):
            return Trajectory(candidate)
    if "simulate" in found and path_ is not None and path_.path != found["simulate"]:
        return Trajectory(found["simulate"])
    return None


# ----------------------------------------------------------------------------------------------
# Command line


def positive_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"'{text}' must be a positive number")
    return value


def style_options():
    """Options every figure takes."""
    common = argparse.ArgumentParser(add_help=False)
    group = common.add_argument_group("style")
    group.add_argument("--format", choices=FORMATS,
                       help="figure format (default: png, or the extension of --out)")
    group.add_argument("--title", metavar="T", help="a title above the figure (default: none)")
    group.add_argument("--width", type=positive_float, metavar="IN",
                       help=f"figure width in inches (default {COLUMN_WIDTH}, one paper column; "
                       "7 for --layout side)")
    group.add_argument("--height", type=positive_float, metavar="IN",
                       help="figure height in inches (default: per figure)")
    group.add_argument("--dpi", type=positive_float, default=300,
                       help="resolution of PNG figures (default 300)")
    group.add_argument("--time-axis", choices=("auto", "linear", "log"), default="auto",
                       help="auto: logarithmic when the output times span two decades or more")
    group.add_argument("-q", "--quiet", action="store_true", help="do not list the files written")
    return common


def add_figure(sub, name, handler, summary, common):
    parser = sub.add_parser(name, parents=[common], help=summary, description=summary,
                            formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.set_defaults(handler=handler, layout="stacked", shares="ingame")
    return parser


def add_layout(parser):
    parser.add_argument("--layout", choices=("stacked", "side"), default="stacked",
                        help="x and y panels one above the other (default, one column wide) "
                        "or side by side (two columns wide)")


def add_shares(parser):
    parser.add_argument("--shares", choices=("ingame", "committed"), default="ingame",
                        help="the point of the simplex: ingame = x_i / sum_k x_k, the shares "
                        "among agents in the game (default); committed = x_i + y_i, counting "
                        "agents in transit to i")


def build_parser():
    parser = argparse.ArgumentParser(prog="plot.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="figure", metavar="FIGURE", required=True)
    common = style_options()
    run = add_figure(sub, "run", command_run, "every figure that a popsim output folder allows: "
                     "trajectory, lambda (tuned runs), simplex (n = 3), validation", common)
    run.add_argument("folder", metavar="DIR", help="a `popsim run` folder (meanfield/, "
                     "ensemble/, validate/, simulate/) or one command's output folder")
    run.add_argument("--out", metavar="FIGDIR", help="where the figures go (default DIR/figures)")
    add_layout(run)
    add_shares(run)
    out_help = "the figure file (default: FIGURE.png in the folder of the first input)"
    trajectory = add_figure(sub, "trajectory", command_trajectory, "x_i(t) and y_i(t) panels",
                            common)
    trajectory.add_argument("source", nargs="?", metavar="FILE_OR_DIR",
                            help="trajectory.csv (popsim meanfield or simulate), or its folder")
    trajectory.add_argument("--ensemble", metavar="FILE_OR_DIR",
                            help="ensemble.csv or its folder: dashed means, 5-95%% bands")
    add_layout(trajectory)
    rate = add_figure(sub, "lambda", command_lambda, "the revision rate lambda(t)", common)
    rate.add_argument("source", nargs="?", metavar="FILE_OR_DIR",
                      help="trajectory.csv or its folder (with summary.json: exact update times)")
    rate.add_argument("--ensemble", metavar="FILE_OR_DIR", help="ensemble.csv or its folder")
    simplex = add_figure(sub, "simplex", command_simplex, "the path of x(t) in the simplex "
                         "(3 strategies)", common)
    simplex.add_argument("source", nargs="?", metavar="FILE_OR_DIR",
                         help="trajectory.csv or its folder, drawn in black")
    simplex.add_argument("--replicate", metavar="FILE_OR_DIR",
                         help="a second trajectory, e.g. ensemble/replicate0, drawn in purple")
    add_shares(simplex)
    validation = add_figure(sub, "validation", command_validation,
                            "sup error against N (popsim validate)", common)
    validation.add_argument("source", metavar="FILE_OR_DIR",
                            help="validation.csv or its folder")
    for figure in (trajectory, rate, simplex, validation):
        figure.add_argument("--out", metavar="FILE", help=out_help)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    inputs = [getattr(args, name, None) for name in ("source", "ensemble", "replicate")]
    if args.figure in ("trajectory", "lambda", "simplex") and not any(inputs):
        parser.error(f"{args.figure}: give a trajectory FILE_OR_DIR, or "
                     f"{'--replicate' if args.figure == 'simplex' else '--ensemble'}")
    try:
        import_numpy()
        args.handler(args)
    except PlotError as error:
        print(f"plot.py: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
