#!/usr/bin/python3
"""tools/plot_tune_bench.py: the figure of a `popsim tune-bench` folder; the code is
python/popsim_plot/tune_bench.py, found as tools/plot.py finds the package (see there)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python"))

from popsim_plot.tune_bench import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
