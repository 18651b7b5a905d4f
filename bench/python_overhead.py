#!/usr/bin/python3
"""The Python side of the Python module's overhead rows (tools/bench_suite.py runs it as its own
process, with PYTHONPATH=build/python; bench/python_baseline_bench.cpp times the same library
calls in C++). Prints one JSON object.

  meanfield [CALLS]   popsim.meanfield(fig1) (T = 30), CALLS times after a warm-up: the median
                      wall (real_s) and process CPU time (cpu_s) of one call, and of its
                      overhead_s: the call's wall time less the C++ work's own (summary's
                      wall_s, measured inside the call from reading the scenario to the
                      summary), i.e. what Python, the binding and the worker thread add
  simulate N          popsim.simulate(fig1 with agents.N = N), once after a warm-up; overhead_s
                      as for meanfield
  ensemble N R        popsim.ensemble(fig1 with agents.N = N, replicates=R, threads=2,
                      keep_paths=True): wall time, and memory: the growth of the peak resident
                      size during the call over the size before it (rss_growth), against the
                      paths array's own size (paths_bytes)
"""
import json
import statistics
import sys
import time
from pathlib import Path

import popsim

FIG1 = Path(__file__).resolve().parent.parent / "tools" / "scenarios" / "paper" / "fig1.toml"


def timed(call):
    wall, cpu = time.perf_counter(), time.process_time()
    result = call()
    return result, time.perf_counter() - wall, time.process_time() - cpu


def status_bytes(field):
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return float(line.split()[1]) * 1024.0
    raise RuntimeError(f"/proc/self/status has no {field}")


def meanfield(calls="200"):
    scenario = popsim.Scenario.from_file(FIG1)
    for _ in range(5):
        popsim.meanfield(scenario)
    samples = [timed(lambda: popsim.meanfield(scenario)) for _ in range(int(calls))]
    return {"real_s": statistics.median(s[1] for s in samples),
            "cpu_s": statistics.median(s[2] for s in samples),
            "overhead_s": statistics.median(s[1] - s[0].summary["wall_s"] for s in samples),
            "calls": int(calls)}


def simulate(agents):
    scenario = popsim.Scenario.from_file(FIG1).set("agents.N", int(agents))
    popsim.simulate(popsim.Scenario.from_file(FIG1).set("agents.N", 1000))
    result, wall, cpu = timed(lambda: popsim.simulate(scenario))
    return {"real_s": wall, "cpu_s": cpu, "overhead_s": wall - result.summary["wall_s"],
            "work_s": result.summary["wall_s"], "events": result.events}


def ensemble(agents, replicates):
    scenario = popsim.Scenario.from_file(FIG1).set("agents.N", int(agents))
    # The threads, pools and allocator are warm, the peak resident size is reset to now.
    popsim.ensemble(scenario, replicates=4, threads=2, keep_paths=True)
    Path("/proc/self/clear_refs").write_text("5")
    before = status_bytes("VmRSS")
    result, wall, cpu = timed(lambda: popsim.ensemble(scenario, replicates=int(replicates),
                                                      threads=2, keep_paths=True))
    return {"real_s": wall, "cpu_s": cpu, "rss_before": before,
            "rss_growth": status_bytes("VmHWM") - before, "paths_bytes": result.paths.nbytes,
            "store_bytes": result.summary["store_bytes"]}


if __name__ == "__main__":
    modes = {"meanfield": meanfield, "simulate": simulate, "ensemble": ensemble}
    if len(sys.argv) < 2 or sys.argv[1] not in modes:
        sys.exit(__doc__)
    print(json.dumps(modes[sys.argv[1]](*sys.argv[2:])))
