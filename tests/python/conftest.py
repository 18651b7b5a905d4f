"""Shared by the tests of the Python module (test_*.py here but test_popsim_plot.py, which
plot_test.sh runs). ctest runs each file with PYTHONPATH=build/python and POPSIM_BINARY set; by
hand:

    PYTHONPATH=build/python POPSIM_BINARY=build/popsim /usr/bin/python3 -m pytest tests/python
"""
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# Child processes (the notebook's kernel, examples, interrupted runs) start in other folders.
os.environ["PYTHONPATH"] = os.pathsep.join(
    os.path.abspath(p) for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p)
PAPER = ROOT / "tools" / "scenarios" / "paper"
FIG1 = PAPER / "fig1.toml"
# fig1, cheap: the tests compare runs, they do not need the paper's sizes.
SMALL = {"agents.N": 1000, "time.horizon": 10.0}


def popsim_binary() -> str:
    path = os.path.abspath(os.environ.get("POPSIM_BINARY", str(ROOT / "build" / "popsim")))
    if not os.access(path, os.X_OK):
        pytest.fail(f"no popsim program at {path} (set POPSIM_BINARY)")
    return path


# popsim validate's exit status for each verdict (README, "Exit status").
VERDICT_STATUS = {"pass": 0, "fail": 1, "inconclusive": 4}


def sets(overrides: dict) -> list:
    """The --set options of the command line for `overrides`."""
    words = []
    for key, value in overrides.items():
        words += ["--set", f"{key}={value}"]
    return words


@pytest.fixture
def cli(tmp_path):
    """run(*words) runs the popsim program in a fresh folder and returns the finished process."""
    def run(*words, check=True):
        done = subprocess.run([popsim_binary(), *map(str, words)], cwd=tmp_path,
                              capture_output=True, text=True)
        if check and done.returncode != 0:
            pytest.fail(f"popsim {' '.join(map(str, words))}: exit {done.returncode}\n"
                        f"{done.stderr}")
        return done
    return run
