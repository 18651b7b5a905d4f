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
  sweep        a sweep's metrics (sweep.csv of ensemble or meanfield --sweep) against a swept
               parameter, one line per value of a second, with the ensemble's 95% intervals;
               and a heat map over two swept parameters
The time axis is logarithmic for a tuned run (lambda changes) whose output times span two
decades or more, e.g. Algorithm 1 over a horizon of 10^4 (--time-axis overrides); lambda is
on a log axis whenever it changes. Strategy i has the same color in every figure.

inputs: what popsim writes (see docs/outputs.md). A `popsim run` folder DIR holds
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
  tools/plot.py sweep out/fig1/ensemble               # after ensemble --sweep K1=.. --sweep K2=..
  tools/plot.py sweep out/sweep --metric t_reach --x rate.lambda --where agents.N=10000
  tools/plot.py run --help                            # the options of one figure

exit status: 0 figures written; 2 bad usage, or an input file missing or malformed.
"""
import argparse
import math
import sys

from .errors import PlotError, missing_module
from .style import COLUMN_WIDTH, FORMATS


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


def add_figure(sub, name, summary, common):
    parser = sub.add_parser(name, parents=[common], help=summary, description=summary,
                            formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.set_defaults(layout="stacked", shares="ingame")
    return parser


def add_inputs(parser, source_help, second=None, second_help=None):
    """FILE_OR_DIR, and the option of a second input that may stand in for it."""
    parser.add_argument("source", nargs="?" if second else None, metavar="FILE_OR_DIR",
                        help=source_help)
    if second:
        parser.add_argument(second, metavar="FILE_OR_DIR", help=second_help)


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
    run = add_figure(sub, "run", "every figure that a popsim output folder allows: "
                     "trajectory, lambda (tuned runs), simplex (n = 3), validation", common)
    run.add_argument("folder", metavar="DIR", help="a `popsim run` folder (meanfield/, "
                     "ensemble/, validate/, simulate/) or one command's output folder")
    run.add_argument("--out", metavar="FIGDIR", help="where the figures go (default DIR/figures)")
    add_layout(run)
    add_shares(run)
    trajectory = add_figure(sub, "trajectory", "x_i(t) and y_i(t) panels", common)
    add_inputs(trajectory, "trajectory.csv (popsim meanfield or simulate), or its folder",
               "--ensemble", "ensemble.csv or its folder: dashed means, 5-95%% bands")
    add_layout(trajectory)
    rate = add_figure(sub, "lambda", "the revision rate lambda(t)", common)
    add_inputs(rate, "trajectory.csv or its folder (with summary.json: exact update times)",
               "--ensemble", "ensemble.csv or its folder")
    simplex = add_figure(sub, "simplex", "the path of x(t) in the simplex (3 strategies)", common)
    add_inputs(simplex, "trajectory.csv or its folder, drawn in black",
               "--replicate", "a second trajectory, e.g. ensemble/replicate0, drawn in purple")
    add_shares(simplex)
    validation = add_figure(sub, "validation", "sup error against N (popsim validate)", common)
    add_inputs(validation, "validation.csv or its folder")
    for figure in (trajectory, rate, simplex, validation):
        figure.add_argument("--out", metavar="FILE", help="the figure file (default: "
                            "FIGURE.png in the folder of the first input)")
    for figure in (trajectory, rate, simplex):
        figure.add_argument("--population", metavar="NAME", help="with several populations: "
                            "the one to draw (required then; default file FIGURE_NAME.png)")
    add_sweep(sub, common)
    return parser


def add_sweep(sub, common):
    sweep = add_figure(sub, "sweep", "a sweep's metrics against a swept parameter (a line per "
                       "value of a second) and as a heat map over two", common)
    sweep.add_argument("folder", metavar="DIR", help="the output folder of popsim ensemble or "
                       "meanfield with --sweep (its sweep.csv), or that sweep.csv")
    sweep.add_argument("--metric", action="append", metavar="M", help="what to draw "
                       "(repeatable): transit_average, t_reach, tail_amplitude, final_lambda or "
                       "a final quantity such as y_final; default: the first three, and "
                       "final_lambda when the rate was tuned")
    sweep.add_argument("--x", metavar="KEY", help="the swept key along the x axis (default: "
                       "the first swept key that --where leaves free)")
    sweep.add_argument("--lines", metavar="KEY", help="one line per value of this swept key "
                       "(default: the other free key, if any)")
    sweep.add_argument("--where", action="append", metavar="KEY=VALUE", help="fix a swept key "
                       "at one of its values, as written in sweep.csv (repeatable); needed when "
                       "more than two keys vary")
    sweep.add_argument("--draw", choices=("lines", "map", "both"), default="both",
                       help="lines (a metric against --x), map (a heat map over --x and "
                       "--lines) or both (default; the map when two keys vary)")
    sweep.add_argument("--x-axis", choices=("auto", "linear", "log"), default="auto",
                       help="auto: logarithmic for positive numbers more evenly spaced in log "
                       "than linearly; values that are not numbers are evenly spaced")
    sweep.add_argument("--out", metavar="FIGDIR", help="where the figures go (default "
                       "DIR/figures): sweep_METRIC.FORMAT and sweep_METRIC_map.FORMAT")


def load_commands():
    """popsim_plot.commands, imported once the command line is understood: with it come numpy
    (matplotlib comes with the first figure), which --help and usage errors need not wait for."""
    try:  # Debian's python3-numpy (tools/setup installs it)
        import numpy  # noqa: F401
    except ImportError:
        raise missing_module("numpy") from None
    from . import commands

    return commands


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    inputs = [getattr(args, name, None) for name in ("source", "ensemble", "replicate")]
    if args.figure in ("trajectory", "lambda", "simplex") and not any(inputs):
        parser.error(f"{args.figure}: give a trajectory FILE_OR_DIR, or "
                     f"{'--replicate' if args.figure == 'simplex' else '--ensemble'}")
    try:
        load_commands().COMMANDS[args.figure](args)
    except PlotError as error:
        print(f"plot.py: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
