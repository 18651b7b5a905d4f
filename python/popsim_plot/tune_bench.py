"""The figure of a `popsim tune-bench` folder: distance to the nearest Nash equilibrium against
time, one line per policy (solid: mean field, dashed: ensemble-mean path of the agents), log time
axis, one panel per game. Reads DIR/curves.csv only, so it can be redrawn without running popsim.

usage: tools/plot_tune_bench.py DIR [--format png|pdf|svg] [--out FILE] [--quiet]
writes DIR/tune_bench.<format> unless --out is given.
exit status: 0 figure written; 2 bad usage, or curves.csv missing or malformed.
"""
import argparse
import csv
import json
import math
import os
import sys

from . import figures
from .errors import PlotError


def read_curves(path):
    """{game: {(policy, mode): ([t], [distance])}} in file order."""
    games = {}
    with open(path, newline="") as handle:
        reader = csv.DictReader(handle)
        need = {"game", "policy", "mode", "t", "distance"}
        if reader.fieldnames is None or not need <= set(reader.fieldnames):
            raise ValueError(f"{path}: expected the columns {sorted(need)}")
        for row in reader:
            t, d = float(row["t"]), float(row["distance"]) if row["distance"] else math.nan
            if t <= 0.0:
                continue  # log time axis
            line = games.setdefault(row["game"], {}).setdefault((row["policy"], row["mode"]),
                                                                ([], []))
            line[0].append(t)
            line[1].append(max(d, 1e-16))
    if not games:
        raise ValueError(f"{path}: no rows")
    return games


def tune_bench_figure(games, threshold=None):
    """The Figure of `games`, {game: {(policy, mode): (t, distance)}} as read_curves returns it
    (mode "meanfield" is drawn solid, any other dashed), with a dotted line at the distance
    `threshold` unless it is None."""
    plt = figures.pyplot()
    columns = min(2, len(games))
    rows = math.ceil(len(games) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.4 * columns, 2.6 * rows), squeeze=False)
    policies = []
    for lines in games.values():
        for policy, _ in lines:
            if policy not in policies:
                policies.append(policy)
    colors = {p: plt.cm.tab10(k % 10) for k, p in enumerate(policies)}
    for ax, (game, lines) in zip(axes.flat, games.items()):
        for (policy, mode), (t, d) in lines.items():
            ax.plot(t, d, color=colors[policy], lw=1.0, ls="-" if mode == "meanfield" else "--",
                    label=policy if mode == "meanfield" else None)
        if threshold:
            ax.axhline(threshold, color="0.4", lw=0.6, ls=":")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(1e-5, 1.0)
        ax.set_title(game, fontsize=8)
        ax.set_xlabel("t", fontsize=8)
        ax.set_ylabel("distance to NE", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(games):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=6, loc="lower left")
    fig.suptitle("solid: mean field, dashed: agents (ensemble mean); dotted: threshold",
                 fontsize=7)
    fig.tight_layout()
    return fig


def threshold_of(folder):
    """The bench's distance threshold from DIR/summary.json, or None."""
    try:
        with open(os.path.join(folder, "summary.json")) as handle:
            return float(json.load(handle)["thresholds"]["distance"])
    except (OSError, KeyError, ValueError):
        return None


def main(argv=None):
    parser = argparse.ArgumentParser(prog="plot_tune_bench.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("DIR", help="a popsim tune-bench output folder")
    parser.add_argument("--format", default="png", choices=["png", "pdf", "svg"])
    parser.add_argument("--out", help="figure file (default DIR/tune_bench.<format>)")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)
    out = args.out or os.path.join(args.DIR, f"tune_bench.{args.format}")
    try:
        games = read_curves(os.path.join(args.DIR, "curves.csv"))
        figures.save(tune_bench_figure(games, threshold_of(args.DIR)), out, args.format, dpi=200,
                     quiet=True)
    except (OSError, ValueError, PlotError) as error:
        print(f"plot_tune_bench.py: {error}", file=sys.stderr)
        return 2
    if not args.quiet:
        print(f"plot_tune_bench.py: wrote {out}")
    return 0
