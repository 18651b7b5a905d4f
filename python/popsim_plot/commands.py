"""What the commands of tools/plot.py do: read the inputs, draw, write the figure files."""
import os

import numpy as np

from . import figures, sweep
from .errors import PlotError
from .readers import (ENSEMBLE_FILE, SUMMARY_FILE, TRAJECTORY_FILE, VALIDATION_FILE, Ensemble,
                      Trajectory, Validation, by_population, input_file, load_ensemble,
                      load_trajectory, load_validation, read_summary)
from .style import FORMATS, Style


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


def draw(args, figure, first, second=None):
    """The Figure `figure` of its inputs (second: the ensemble or the replicate, or None), in
    the style the command line asks for."""
    style = Style.of(figure, args.layout, args.width, args.height, dpi=args.dpi,
                     time_axis=args.time_axis, title=args.title)
    if figure == "trajectory":
        return figures.trajectory_figure(first, second, style, args.layout)
    if figure == "lambda":
        return figures.lambda_figure(first, second, style)
    if figure == "simplex":
        return figures.simplex_figure(first, second, style, args.shares)
    return figures.validation_figure(first, style)


def write_figure(args, figure, path, fmt, first, second=None):
    """Draws `figure` of its inputs and writes it to `path` in the format `fmt`."""
    figures.save(draw(args, figure, first, second), path, fmt, args.dpi, args.quiet)


def optional(loader, source):
    return loader(source) if source is not None else None


def home_of(*sources):
    """The folder of the first given input: where a figure goes by default."""
    first = next(s for s in sources if s is not None)
    return os.path.dirname(first.path)


# What one figure reads: the loader of FILE_OR_DIR, then the option naming a second input and its
# loader (None, None for a figure of one input).
FIGURE_INPUTS = {"trajectory": (load_trajectory, "ensemble", load_ensemble),
                 "lambda": (load_trajectory, "ensemble", load_ensemble),
                 "simplex": (load_trajectory, "replicate", load_trajectory),
                 "validation": (load_validation, None, None)}


def command_figure(args):
    """One figure (trajectory, lambda, simplex or validation) of the inputs that the command line
    names, into --out or FIGURE.png beside the first input."""
    load_first, option, load_second = FIGURE_INPUTS[args.figure]
    first = optional(load_first, args.source)
    second = optional(load_second, getattr(args, option)) if option else None
    home = home_of(first, second)
    name = args.figure
    if args.figure != "validation":
        first, second, name = one_population(args, first, second)
    out, fmt = output_path(args.out, home, name, args.format)
    write_figure(args, args.figure, out, fmt, first, second)


def one_population(args, first, second):
    """The inputs restricted to the population --population names (and the default figure
    name FIGURE_NAME); the inputs themselves when they have one population."""
    parts = populations_of(first, second, None)
    if parts == [(None, (first, second, None))]:
        if args.population is not None:
            source = first if first is not None else second
            raise PlotError(source.path, "has one population: --population does not apply")
        return first, second, args.figure
    names = [p for p, _ in parts]
    if args.population not in names:
        source = first if first is not None else second
        what = f"no population '{args.population}'" if args.population else "several populations"
        raise PlotError(source.path, f"{what}: choose one with --population (allowed: "
                        f"{', '.join(names)})")
    views = dict(parts)[args.population]
    return views[0], views[1], f"{args.figure}_{args.population}"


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
    folder = args.out or os.path.join(args.folder, "figures")
    if os.path.splitext(folder)[1].lower().lstrip(".") in FORMATS:
        raise PlotError(folder, "--out of 'run' is a folder for all figures, not a file")
    fmt = args.format or "png"
    trajectory = optional(Trajectory, found.get("meanfield") or found.get("simulate"))
    ensemble = optional(Ensemble, found.get("ensemble"))
    replicate = find_replicate(found, trajectory)
    validation = optional(Validation, found.get("validate"))  # all read before any is drawn

    def write(figure, first, second=None, population=None):
        name = figure_name(population)(figure)
        write_figure(args, figure, os.path.join(folder, f"{name}.{fmt}"), fmt, first, second)

    def skip(figure, why):
        if not args.quiet:
            print(f"skipped {figure}: {why}")

    # Several populations: each population's figures (trajectory_<p>, lambda_<p>, simplex_<p>).
    for population, (views, ensemble_view, replicate_view) in populations_of(
            trajectory, ensemble, replicate):
        named = figure_name(population)
        if views is not None or ensemble_view is not None:
            write("trajectory", views, ensemble_view, population)
            if figures.tuned(views, ensemble_view):
                write("lambda", views, ensemble_view, population)
            else:
                skip(named("lambda"), "the revision rate never changes")
        shown = [s for s in (views, replicate_view) if s is not None]
        if shown and shown[0].n == 3:
            write("simplex", views, replicate_view, population)
        elif shown:
            skip(named("simplex"), f"{shown[0].n} strategies, the simplex plot needs 3")
    if validation is not None:
        write("validation", validation)


def figure_name(population):
    return lambda figure: figure if population is None else f"{figure}_{population}"


def populations_of(trajectory, ensemble, replicate):
    """[(population, (trajectory, ensemble, replicate))] per population (None: just one), each
    input restricted to that population; the inputs must name the same populations."""
    sources = [(s, dict(by_population(s))) for s in (trajectory, ensemble, replicate)]
    given = [(s, parts) for s, parts in sources if s is not None]
    order = list(given[0][1]) if given else [None]
    for source, parts in given[1:]:
        if list(parts) != order:
            raise PlotError(source.path, f"has the populations {list(parts)}, expected {order}")
    return [(p, tuple(parts.get(p) for _, parts in sources)) for p in order]


def find_replicate(found, trajectory):
    """One stochastic run for the simplex: ensemble/replicate0, else simulate/ beside meanfield/."""
    if "ensemble" in found:
        candidate = os.path.join(os.path.dirname(found["ensemble"]), "replicate0", TRAJECTORY_FILE)
        if os.path.isfile(candidate):
            return Trajectory(candidate)
    if "simulate" in found and trajectory is not None and trajectory.path != found["simulate"]:
        return Trajectory(found["simulate"])
    return None


def default_metrics(data):
    """transit_average, t_reach, tail_amplitude, and final_lambda when the rate was tuned: it
    ends other than the swept rate.lambda, or (rate.lambda not swept) differs between points."""
    metrics = [m for m in sweep.METRICS[:3] if m in data.metrics]
    if "final_lambda" in data.metrics:
        final = data.statistic("final_lambda")[0]
        if "rate.lambda" in data.keys:
            swept = sweep.as_numbers(data.values["rate.lambda"])
            tuned = swept is None or bool(np.any(np.abs(final - np.array(swept)) > 0))
        else:
            finite = final[np.isfinite(final)]
            tuned = finite.size > 0 and np.ptp(finite) > 0
        if tuned:
            metrics.append("final_lambda")
    if not metrics:
        raise PlotError(data.path, "no sweep metrics in this sweep.csv (written by an older "
                        f"popsim?); give --metric, one of {', '.join(data.metrics)}")
    return metrics


def command_sweep(args):
    """The figures of a sweep into FIGDIR (default DIR/figures): per metric, the lines figure and,
    when two keys vary, the heat map."""
    data = sweep.load_sweep(args.folder)
    x_key, line_key, fixed = sweep.layout(data, args.x, args.lines, args.where)
    if args.draw == "map" and line_key is None:
        raise PlotError(data.path, "a heat map needs two swept keys that vary; only "
                        f"{x_key} does")
    metrics = args.metric or default_metrics(data)
    for metric in metrics:
        data.statistic(metric)  # every metric checked before any figure is drawn
    home = args.folder if os.path.isdir(args.folder) else os.path.dirname(data.path)
    folder = args.out or os.path.join(home, "figures")
    if os.path.splitext(folder)[1].lower().lstrip(".") in FORMATS:
        raise PlotError(folder, "--out of 'sweep' is a folder for all figures, not a file")
    fmt = args.format or "png"
    for metric in metrics:
        if args.draw in ("lines", "both"):
            style = Style.of("sweep", width=args.width, height=args.height, dpi=args.dpi,
                             title=args.title)
            figures.save(sweep.sweep_lines_figure(data, metric, x_key, line_key, fixed, style,
                                                  args.x_axis),
                         os.path.join(folder, f"sweep_{metric}.{fmt}"), fmt, args.dpi,
                         args.quiet)
        if args.draw in ("map", "both") and line_key is not None:
            style = Style.of("sweep_map", width=args.width, height=args.height, dpi=args.dpi,
                             title=args.title)
            figures.save(sweep.sweep_map_figure(data, metric, x_key, line_key, fixed, style),
                         os.path.join(folder, f"sweep_{metric}_map.{fmt}"), fmt, args.dpi,
                         args.quiet)
    if args.draw == "both" and line_key is None and not args.quiet:
        print(f"skipped the heat maps: only {x_key} varies")


COMMANDS = {"run": command_run, "trajectory": command_figure, "lambda": command_figure,
            "simplex": command_figure, "validation": command_figure, "sweep": command_sweep}
