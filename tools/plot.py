#!/usr/bin/python3
"""tools/plot.py: figures from popsim's output files; the code is the package python/popsim_plot.

The package is found from this script's real location (links resolved): ../python in the source
tree, and likewise PREFIX/share/popsim/python beside PREFIX/share/popsim/tools/ once installed.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python"))

from popsim_plot.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
