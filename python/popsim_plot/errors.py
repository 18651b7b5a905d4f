"""The one error type of popsim_plot. It imports nothing heavy, so that the command line can
report any problem, a missing numpy or matplotlib included, in the same form."""
import sys


class PlotError(Exception):
    """A problem with an input or output path; reported as 'plot.py: error: PATH: MESSAGE'."""

    def __init__(self, path, message):
        super().__init__(f"{path}: {message}")


def missing_module(name):
    return PlotError(sys.executable, f"the Python module '{name}' is missing; tools/setup "
                     "installs it (python3-matplotlib, python3-numpy)")
