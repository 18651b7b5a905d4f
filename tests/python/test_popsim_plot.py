#!/usr/bin/python3
"""Unit tests of python/popsim_plot, run by tests/cli/plot_test.sh (plain asserts, so pytest can
collect the same test_ functions): the figures draw any object that has the attributes their
docstrings name, as a Python API's result objects will, and the command line imports neither
numpy nor matplotlib before it has read its arguments.

    /usr/bin/python3 tests/python/test_popsim_plot.py
"""
import os
import subprocess
import sys
import traceback
from types import SimpleNamespace

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGE_FOLDER = os.path.join(ROOT, "python")
DATA = os.path.join(ROOT, "tests", "data", "plot")
sys.path.insert(0, PACKAGE_FOLDER)

import numpy as np  # noqa: E402

from popsim_plot import figures, readers, sweep  # noqa: E402

# The attributes that the module docstring of popsim_plot.figures documents.
TRAJECTORY = ("n", "t", "x", "y_to", "lam", "lambda_updates", "label", "path")
ENSEMBLE = ("n", "quantities", "label", "path")
VALIDATION = ("N", "sup_error", "ci95", "path_error", "slope")


def only(source, names):
    """An object with nothing but the named attributes of `source`."""
    return SimpleNamespace(**{name: getattr(source, name) for name in names})


def pixels(fig):
    fig.canvas.draw()
    image = np.asarray(fig.canvas.buffer_rgba()).copy()
    figures.plt.close(fig)
    return image


def read(folder, name):
    return getattr(readers, f"load_{name}")(os.path.join(DATA, folder))


def test_figures_draw_objects_with_only_the_documented_attributes():
    mean_field, ensemble = read("fig1/meanfield", "trajectory"), read("fig1/ensemble", "ensemble")
    replicate = read("fig1/ensemble/replicate0", "trajectory")
    tuned, tuned_ensemble = read("tuned/meanfield", "trajectory"), read("tuned/ensemble",
                                                                         "ensemble")
    validation = read("fig1/validate", "validation")
    cases = {
        "trajectory": (figures.trajectory_figure, [(mean_field, TRAJECTORY), (ensemble, ENSEMBLE)]),
        "trajectory of a tuned run": (figures.trajectory_figure,
                                      [(tuned, TRAJECTORY), (tuned_ensemble, ENSEMBLE)]),
        "lambda": (figures.lambda_figure, [(tuned, TRAJECTORY), (tuned_ensemble, ENSEMBLE)]),
        "simplex": (figures.simplex_figure, [(mean_field, TRAJECTORY), (replicate, TRAJECTORY)]),
        "validation": (figures.validation_figure, [(validation, VALIDATION)]),
    }
    for what, (figure, inputs) in cases.items():
        from_files = pixels(figure(*[source for source, _ in inputs]))
        from_objects = pixels(figure(*[only(source, names) for source, names in inputs]))
        assert np.array_equal(from_files, from_objects), f"{what}: the figures differ"


def test_a_trajectory_made_in_memory_draws_in_every_figure():
    t = np.linspace(0.0, 10.0, 101)
    x = np.column_stack([0.4 + 0.1 * np.cos(t), 0.3 - 0.1 * np.cos(t), np.full(t.shape, 0.2)])
    result = SimpleNamespace(n=3, t=t, x=x, y_to=np.full(x.shape, 0.1 / 3), lam=np.ones(t.shape),
                             lambda_updates=None, label="from memory", path="<result>")
    for figure in (figures.trajectory_figure, figures.lambda_figure, figures.simplex_figure):
        assert pixels(figure(result)).shape[2] == 4, figure.__name__


def test_an_ensemble_of_one_replicate_gets_no_band():
    t = np.linspace(0.0, 10.0, 11)
    one = {"t": t, "mean": np.full(t.shape, 0.3), "q05": np.full(t.shape, 0.3),
           "q95": np.full(t.shape, 0.3)}
    quantities = {name: dict(one) for name in ("x1", "x2", "y1", "y2", "lambda")}
    single = SimpleNamespace(n=2, quantities=quantities, label="mean of 1 runs", path="<one>")
    spread = dict(one, q95=one["q95"] + 0.1)
    several = SimpleNamespace(n=2, quantities=dict(quantities, x1=spread), label="mean of 2 runs",
                              path="<two>")
    for figure in (figures.trajectory_figure, figures.lambda_figure):
        fig = figure(None, single)
        bands = [c for ax in fig.axes for c in ax.collections]
        texts = [text.get_text() for legend in fig.findobj(figures.mpl.legend.Legend)
                 for text in legend.get_texts()]
        assert not bands, f"{figure.__name__}: a band for one replicate"
        assert not any("95%" in text for text in texts), texts
        figures.plt.close(fig)
    fig = figures.trajectory_figure(None, several)
    assert len([c for ax in fig.axes for c in ax.collections]) == 1, "x1's band is missing"
    figures.plt.close(fig)


def test_sweep_figures_draw_an_object_with_the_documented_attributes():
    """A sweep made in memory (path, keys, values, ensemble, statistic): the lines figure has a
    line per value of the second key with error bars, lower bounds as open markers; the heat
    map a cell per point with its interval."""
    keys = ["rate.lambda", "protocol.kind"]
    values = {"rate.lambda": ["0.01", "0.1", "1"] * 2,
              "protocol.kind": ["smith"] * 3 + ["logit"] * 3}
    mean = np.array([5.0, 3.0, 30.0, 6.0, 4.0, 30.0])
    ci95 = np.array([0.5, 0.4, 0.0, 0.6, 0.5, 0.0])
    lower = np.array([False, False, True, False, False, True])
    data = SimpleNamespace(path="<sweep>", keys=keys, values=values, ensemble=True,
                           statistic=lambda metric: (mean, ci95, "95% interval of the mean",
                                                     lower))
    fig = sweep.sweep_lines_figure(data, "t_reach", "rate.lambda", "protocol.kind")
    ax = fig.axes[0]
    assert ax.get_xscale() == "log", "0.01, 0.1, 1 are evenly spaced in log"
    open_markers = [line for line in ax.get_lines() if line.get_markerfacecolor() == "white"
                    and len(line.get_xdata()) > 0]
    assert len(open_markers) == 2, "one lower bound per line"
    bars = [c for c in ax.collections if len(c.get_segments()) == 3]
    assert len(bars) == 2, "error bars for both lines"
    figures.plt.close(fig)
    fig = sweep.sweep_map_figure(data, "t_reach", "rate.lambda", "protocol.kind")
    texts = sorted(text.get_text() for text in fig.axes[0].texts)
    assert texts == sorted(["5\n\u00b10.5", "3\n\u00b10.4", "> 30\n\u00b10", "6\n\u00b10.6",
                            "4\n\u00b10.5", "> 30\n\u00b10"]), texts
    figures.plt.close(fig)


def test_sweep_axes():
    assert sweep.axis_positions(["1", "2", "3"], "auto")[1:] == (False, False)
    assert sweep.axis_positions(["0.001", "0.01", "0.1", "1"], "auto")[1:] == (True, False)
    assert sweep.axis_positions(["1", "100"], "auto")[1:] == (True, False)
    where, log, categorical = sweep.axis_positions(["smith", "logit"], "auto")
    assert where == {"smith": 0.0, "logit": 1.0} and not log and categorical


def test_the_command_line_imports_neither_numpy_nor_matplotlib():
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import popsim_plot.cli; "
            "print(sorted(m for m in ('numpy', 'matplotlib') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code, PACKAGE_FOLDER], capture_output=True,
                          text=True, check=True)
    assert done.stdout.strip() == "[]", done.stdout


if __name__ == "__main__":
    tests = [test for name, test in sorted(globals().items()) if name.startswith("test_")]
    failed = 0
    for test in tests:
        try:
            test()
        except Exception:  # every failure is reported, and the other tests still run
            failed += 1
            print(f"FAIL: {test.__name__}", file=sys.stderr)
            traceback.print_exc()
    print(f"test_popsim_plot: {len(tests) - failed} passed, {failed} failed")
    sys.exit(1 if failed else 0)
