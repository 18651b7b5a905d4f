"""What the commands of tools/plot.py do: read the inputs, draw, write the figure files."""
import os

from .errors import PlotError
from .figures import lambda_figure, save, simplex_figure, trajectory_figure, tuned, \
    validation_figure
from .readers import (ENSEMBLE_FILE, SUMMARY_FILE, TRAJECTORY_FILE, VALIDATION_FILE, Ensemble,
                      Trajectory, Validation, input_file, load_ensemble, load_trajectory,
                      load_validation, read_summary)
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


def style_for(args, figure):
    return Style.of(figure, args.layout, args.width, args.height, dpi=args.dpi,
                    time_axis=args.time_axis, title=args.title)


def write_figure(args, figure, path, fmt, draw):
    """Draws the figure (draw(style) -> Figure) in the style the command line asks for."""
    style = style_for(args, figure)
    save(draw(style), path, fmt, style.dpi, args.quiet)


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




COMMANDS = {"run": command_run, "trajectory": command_trajectory, "lambda": command_lambda,
            "simplex": command_simplex, "validation": command_validation}
