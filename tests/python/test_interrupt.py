"""Ctrl-C: SIGINT to a Python process running a long call raises KeyboardInterrupt there within
a second, and the process's next runs give the results they always give (the stop request was
cleared, nothing half-done was kept)."""
import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import FIG1

CHILD = r"""
import sys, time
import numpy as np
import popsim

long_runs = {  # each runs for many seconds
    "ensemble": lambda s: popsim.ensemble(s.set("agents.N", 10**6), replicates=64, threads=2),
    "simulate": lambda s: popsim.simulate(s.set({"agents.N": 10**8, "time.horizon": 100.0})),
    "meanfield": lambda s: popsim.meanfield(s.set({"time.horizon": 1e6, "time.output_step": 1.0,
                                                   "rate.policy": "fixed"})),
}
scenario = popsim.Scenario.from_file(sys.argv[1])
small = scenario.copy().set({"agents.N": 1000, "time.horizon": 5.0})
before = popsim.ensemble(small, replicates=3, threads=2)
print("ready", flush=True)
try:
    long_runs[sys.argv[2]](scenario)
    print("finished", flush=True)
    sys.exit(1)
except KeyboardInterrupt:
    print(f"interrupted {time.monotonic():.6f}", flush=True)
after = popsim.ensemble(small, replicates=3, threads=2)
same = np.array_equal(before.mean, after.mean, equal_nan=True)
print("same" if same else "different", flush=True)
"""


@pytest.mark.parametrize("run", ["ensemble", "simulate", "meanfield"])
def test_ctrl_c_stops_a_long_run_within_a_second(run):
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(FIG1), run],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             env=os.environ.copy())
    try:
        assert child.stdout.readline().strip() == "ready", child.stderr.read()
        time.sleep(0.5)  # well into the long run
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=60)
    finally:
        child.kill()
    lines = out.split()
    assert child.returncode == 0, f"{out}\n{err}"
    assert lines[0] == "interrupted", out
    assert float(lines[1]) - sent < 1.0, f"KeyboardInterrupt {float(lines[1]) - sent:.3f} s late"
    assert lines[2] == "same", out
