"""The figures: trajectory (x_i(t), y_i(t)), lambda (the revision rate), simplex (the path of the
state, n = 3) and validation (sup error against N), and writing them to files.

Each figure function takes data objects and returns a matplotlib Figure; it reads only the
attributes that its docstring names, so the objects of popsim_plot.readers (read from files) and
any others with those attributes (duck typing) draw alike. The attributes:

  a trajectory (readers.Trajectory)
    n               the number of strategies
    t               the output times, increasing (numpy array, length T)
    x, y_to         x_i(t), the shares playing i, and y_i(t), the shares in transit to i (T x n)
    lam             lambda(t) at the output times (length T)
    lambda_updates  the exact updates of lambda, [[t, lambda], ...] (K x 2 array) from
                    [0, lambda_0] on, or None: then the changes of `lam` stand for them
    label           what the line is in the legend, e.g. 'mean field', 'replicate 0'
    path            names the data in error messages
  an ensemble (readers.Ensemble)
    n               the number of strategies
    quantities      {name: {"t": ..., "mean": ..., "q05": ..., "q95": ...}} (numpy arrays, one
                    value per output time; the mean of x_i and y_i finite, NaN allowed elsewhere)
                    for "x1".."xn", "y1".."yn" and optionally "lambda"
    label, path     as for a trajectory, e.g. 'mean of 16 runs'
  a validation (readers.Validation)
    N, sup_error    the numbers of agents and the mean sup error for each (positive arrays)
    ci95            the half-width of the 95% confidence interval of sup_error (>= 0)
    path_error      the error of the ensemble-mean path (drawn only when all finite)
    slope           the fitted slope of log error against log N, or None: fitted here

A style (popsim_plot.style.Style) sets the size, resolution, time axis and title; None gives
the figure's default.
"""
import math
import os
import sys
import tempfile

import numpy as np

from .errors import PlotError, missing_module
from .readers import is_number
from .style import BAND_ALPHA, DASHED, RC_PARAMS, REPLICATE_COLOR, STRATEGY_COLORS, Style

mpl = plt = None  # matplotlib and pyplot, imported by pyplot()


def pyplot():
    """matplotlib.pyplot, imported on the first call (files only, no display) so that reading
    errors are reported without waiting for it. A program that imported pyplot itself keeps its
    backend (the Python module's figures in a notebook are shown inline)."""
    global mpl, plt
    if plt is None:
        try:  # Debian's python3-matplotlib (tools/setup installs it)
            import matplotlib

            if "matplotlib.pyplot" not in sys.modules:
                matplotlib.use("Agg")
            import matplotlib.pyplot
        except ImportError:
            raise missing_module("matplotlib") from None
        mpl, plt = matplotlib, matplotlib.pyplot
    return plt


def new_figure(style):
    """A figure of the style's size, in the house style (set in matplotlib's global rcParams, so
    that it holds when the figure is saved)."""
    pyplot().rcParams.update(RC_PARAMS)
    return plt.figure(figsize=(style.width, style.height))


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


def tuned(trajectory, ensemble):
    """Whether lambda(t) varies anywhere: the mark of a tuned run."""
    if trajectory is not None and (len(rate_steps(trajectory)) > 1 or np.ptp(trajectory.lam) > 0):
        return True
    stats = ensemble.quantities.get("lambda") if ensemble is not None else None
    if stats is None:
        return False
    values = np.concatenate([stats[k] for k in ("mean", "q05", "q95")])
    values = values[np.isfinite(values)]
    # The mean of R equal rates may differ from them in the last bit: that is no tuning.
    return values.size > 0 and np.ptp(values) > 1e-12 * np.abs(values).max()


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


def has_spread(stats):
    """Whether the 5-95% band of an ensemble quantity has any width. An ensemble of one
    replicate has none (q05 = q95 = its value): it gets no band, rather than one that claims
    a spread of runs that was never measured."""
    low, high = stats["q05"], stats["q95"]
    finite = np.isfinite(low) & np.isfinite(high)
    return bool(np.any(high[finite] > low[finite]))


def ensemble_has_spread(ensemble):
    return any(has_spread(stats) for stats in ensemble.quantities.values())


def draw_statistics(ax, stats, color, log):
    """An ensemble quantity: the mean as a dashed line over its shaded 5-95% band (no band
    when it has no width anywhere, see has_spread)."""
    keep = drawable(stats["t"], log) & np.isfinite(stats["mean"])
    t = stats["t"][keep]
    low, high = stats["q05"][keep], stats["q95"][keep]
    if has_spread(stats):
        ax.fill_between(t, low, high, color=color, alpha=BAND_ALPHA, linewidth=0)
    ax.plot(t, stats["mean"][keep], color=color, linestyle=DASHED, linewidth=1.0)


def style_entries(trajectory, ensemble):
    """Legend entries that say which line is which source."""
    entries = []
    if trajectory is not None:
        entries.append((handle(color="0.25", linestyle="-"), trajectory.label))
    if ensemble is not None:
        entries.append((handle(color="0.25", linestyle=DASHED, linewidth=1.0),
                        ensemble.label))
        if ensemble_has_spread(ensemble):
            band = mpl.patches.Patch(color="0.25", alpha=BAND_ALPHA, linewidth=0)
            entries.append((band, "5\u201395% of runs"))
    return entries


def finish(fig, style):
    if style.title:
        fig.suptitle(style.title)
    return fig


# ----------------------------------------------------------------------------------------------
# The figures


def strategies_of(trajectory, ensemble):
    """n, checked to agree between the trajectory and the ensemble."""
    sources = [s for s in (trajectory, ensemble) if s is not None]
    if len({s.n for s in sources}) > 1:
        raise PlotError(ensemble.path, f"has {ensemble.n} strategies, {trajectory.path} has "
                        f"{trajectory.n}")
    return sources[0].n


def all_times(trajectory, ensemble):
    parts = [trajectory.t] if trajectory is not None else []
    if ensemble is not None:
        parts += [stats["t"] for stats in ensemble.quantities.values()]
    return np.concatenate(parts)


def trajectory_figure(trajectory, ensemble=None, style=None, layout="stacked"):
    """x_i(t) and y_i(t), as in the paper's Figs. 1-3: the trajectory as solid lines, the
    ensemble as dashed means in shaded 5-95% bands (either may be None, not both), the x panel
    above the y panel (layout "stacked") or beside it ("side").
    Reads trajectory.n, t, x, y_to, lam, lambda_updates, label, path; ensemble.n, quantities,
    label, path (see the module docstring)."""
    style = style or Style.of("trajectory", layout)
    n = strategies_of(trajectory, ensemble)
    times = all_times(trajectory, ensemble)
    log = log_time_wanted(times, style.time_axis, tuned(trajectory, ensemble))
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
                draw_statistics(ax, ensemble.quantities.get(f"{var}{i + 1}"), color, log)
            if trajectory is not None:
                keep = drawable(trajectory.t, log)
                values = trajectory.x if var == "x" else trajectory.y_to
                ax.plot(trajectory.t[keep], values[keep, i], color=color)
        ax.set_ylabel(f"${var}_i(t)$")
        set_time_axis(ax, times, log, label=not stacked or var == "y")
    axes[1].set_ylim(bottom=0)  # shares in transit are >= 0; hides rounding noise like -1e-17
    strategies = [(handle(color=strategy_color(i, n)), strategy_label(i, n))
                  for i in range(n)]
    legends_above(legend_ax, [strategies, style_entries(trajectory, ensemble)])
    return finish(fig, style)


def rate_steps(trajectory):
    """lambda(t) of a trajectory as a step function: its update times and values."""
    updates = trajectory.lambda_updates
    if updates is None:  # no summary: the changes seen on the output grid
        change = np.concatenate(([True], np.diff(trajectory.lam) != 0))
        updates = np.column_stack((trajectory.t[change], trajectory.lam[change]))
    return updates


def lambda_figure(trajectory, ensemble=None, style=None):
    """The revision rate lambda(t): the trajectory's steps (dots at updates), the ensemble's
    mean and band (either may be None, not both).
    Reads trajectory.t, lam, lambda_updates, label; ensemble.quantities, label, path."""
    style = style or Style.of("lambda")
    stats = ensemble.quantities.get("lambda") if ensemble is not None else None
    if trajectory is None and stats is None:
        raise PlotError(ensemble.path, "no rows for the quantity 'lambda'")
    times = all_times(trajectory, ensemble)
    log = log_time_wanted(times, style.time_axis, tuned(trajectory, ensemble))
    updates = rate_steps(trajectory) if trajectory is not None else None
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
    entries = style_entries(trajectory, ensemble)
    if trajectory is not None:
        entries.insert(1, (handle(color="black", marker="o", markersize=2.5,
                                  linestyle="none"), "update"))
    legends_above(ax, [entries[:2], entries[2:]])
    return finish(fig, style)


def simplex_corners():
    """Where e_1, e_2, e_3 sit in the plane: an equilateral triangle, e_3 on top."""
    return np.array([[0.0, 0.0], [1.0, 0.0], [0.5, math.sqrt(3) / 2]])


def simplex_points(trajectory, shares):
    """Points of the plane for the rows of a trajectory (see simplex_figure)."""
    z = trajectory.x + trajectory.y_to if shares == "committed" else trajectory.x
    total = z.sum(axis=1, keepdims=True)
    if np.any(total <= 0):
        line = int(np.argmax(total[:, 0] <= 0)) + 2
        raise PlotError(trajectory.path, f"line {line}: no agent in the game, the in-game shares "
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


def simplex_figure(trajectory, replicate=None, style=None, shares="ingame"):
    """The path of the state in the simplex: the trajectory, e.g. the mean field (black), and a
    replicate (purple, a color no strategy of the three has); either may be None, not both.
    The point is x_i / sum_k x_k (shares "ingame") or x_i + y_i ("committed").
    Reads n, x, y_to, label, path of each; both have n = 3."""
    style = style or Style.of("simplex")
    for source in (trajectory, replicate):
        if source is not None and source.n != 3:
            raise PlotError(source.path, f"has {source.n} strategies; the simplex plot needs 3")
    fig = new_figure(style)
    ax = fig.subplots()
    ax.set_aspect("equal")
    ax.axis("off")
    draw_simplex_frame(ax)
    entries = []
    # The mean field first, the replicate over it: they often nearly coincide.
    for source, color, width in ((trajectory, "black", 1.1), (replicate, REPLICATE_COLOR, 0.7)):
        if source is None:
            continue
        points = simplex_points(source, shares)
        ax.plot(points[:, 0], points[:, 1], color=color, linewidth=width, zorder=2)
        ax.plot(*points[0], "o", color=color, markersize=3.5, zorder=3)
        ax.plot(*points[-1], "s", color=color, markersize=3.5, zorder=3)
        entries.append((handle(color=color, linewidth=width), source.label))
    marks = [(handle(color="0.3", marker=m, linestyle="none", markersize=3.5), text)
             for m, text in (("o", "$t = 0$"), ("s", "end"))]
    legends_above(ax, [entries + marks])
    return finish(fig, style)


def validation_figure(validation, style=None):
    """Sup error against N, log-log, with 95% confidence intervals and an N^(-1/2) line.
    Reads validation.N, sup_error, ci95, path_error, slope."""
    style = style or Style.of("validation")
    fig = new_figure(style)
    ax = fig.subplots()
    N, error, ci = validation.N, validation.sup_error, validation.ci95
    # A lower end of the interval at or below 0 cannot be drawn on a log axis: stop just above.
    below = np.minimum(ci, error * (1 - 1e-3))
    slope = validation.slope
    if slope is None and len(N) >= 2:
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


def save(fig, path, fmt, dpi=300, quiet=False):
    """Writes the figure whole or not at all (a temporary file renamed into place)."""
    folder = os.path.dirname(os.path.abspath(path))
    metadata = {"png": {"Software": None}, "pdf": {"CreationDate": None, "Producer": None},
                "svg": {"Date": None}}[fmt]  # no dates or versions: the same input, same bytes
    temporary = None
    try:
        os.makedirs(folder, exist_ok=True)
        descriptor, temporary = tempfile.mkstemp(prefix=".plot-", suffix=f".{fmt}", dir=folder)
        os.close(descriptor)
        # The ids inside an SVG from a fixed salt, not a random one, whatever style drew it.
        with pyplot().rc_context({"svg.hashsalt": RC_PARAMS["svg.hashsalt"]}):
            fig.savefig(temporary, format=fmt, dpi=dpi, metadata=metadata)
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

