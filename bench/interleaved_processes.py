#!/usr/bin/python3
"""Whole-process times of a few commands, run in turn (A B C A B C ...) so that every command
sees the same load: for comparing two builds' binaries (bench/RESULTS.md) on a shared machine,
where the suite's medians of separate runs (tools/bench_suite.py) move with the neighbours.

usage: bench/interleaved_processes.py ROUNDS COMMAND...

Each COMMAND is one shell-quoted string; @I in it becomes the round's number (for a fresh
--out folder per run). Each run is forked and reaped here (stdout and stderr to /dev/null);
its CPU time is the child's user + system time from wait4, its wall time spawn to reap.
Prints per command the median and the 10th percentile of both, and the fastest wall time:
on a loaded machine the low percentiles are the figures closest to the program's own cost.
Exits 1 if a run fails (its status named), 2 on bad usage.
"""
import os
import shlex
import statistics
import sys
import time


def timed_run(argv: list) -> tuple:
    """(CPU ms, wall ms, exit status) of one run of argv."""
    start = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        try:
            os.execv(argv[0], argv)
        finally:
            os._exit(127)
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - start
    return (usage.ru_utime + usage.ru_stime) * 1e3, wall * 1e3, os.waitstatus_to_exitcode(status)


def percentile(values: list, p: float) -> float:
    ordered = sorted(values)
    return ordered[int(p * (len(ordered) - 1))]


def main() -> int:
    if len(sys.argv) < 3 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 1:
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        return 2
    rounds, commands = int(sys.argv[1]), sys.argv[2:]
    cpu = {c: [] for c in commands}
    wall = {c: [] for c in commands}
    for i in range(rounds):
        for command in commands:
            argv = shlex.split(command.replace("@I", str(i)))
            used, elapsed, status = timed_run(argv)
            if status != 0:
                print(f"interleaved_processes: exit status {status}: {command}", file=sys.stderr)
                return 1
            cpu[command].append(used)
            wall[command].append(elapsed)
    for command in commands:
        c, w = cpu[command], wall[command]
        print(f"cpu median {statistics.median(c):6.2f} p10 {percentile(c, 0.1):6.2f} | wall median "
              f"{statistics.median(w):6.2f} p10 {percentile(w, 0.1):6.2f} min {min(w):6.2f} ms  "
              f"{command}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
