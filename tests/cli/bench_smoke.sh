#!/usr/bin/env bash
# The benchmark suite's driver (tools/bench_suite.py) without timing anything: its plan
# (--dry-run), its parsers on canned Google Benchmark and `popsim simulate` output, the
# summary rows (median, min, max, target status, failed probes), RESULTS.md regeneration that
# keeps the text around the markers, and that every benchmark it runs exists in popsim_bench.
# Usage: bash bench_smoke.sh <popsim-binary> <repo-root>
set -euo pipefail
popsim=${1:?usage: bench_smoke.sh <popsim-binary> <repo-root>}
root=${2:?usage: bench_smoke.sh <popsim-binary> <repo-root>}
suite=$root/tools/bench_suite.py
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The plan, full and quick, prints without a build.
/usr/bin/python3 "$suite" --dry-run >"$work/plan"
/usr/bin/python3 "$suite" --dry-run --quick >"$work/plan-quick"
for needle in BM_SuiteFig1Reference/1000000/10 BM_RandomFloor "agents.N=100000000" \
  BM_EnsembleFig1/2 "target >= 30" "target <= 32 B" BM_TauLeapFig1/12 "target <= 1.5"; do
  grep -qF -- "$needle" "$work/plan" || { echo "FAIL: plan lacks '$needle'" >&2; exit 1; }
done
if grep -qF "agents.N=100000000" "$work/plan-quick"; then
  echo "FAIL: --quick plan runs N = 10^8" >&2
  exit 1
fi

# Every benchmark the suite runs is in this build's popsim_bench (catches renames).
bench=$(dirname "$popsim")/bench/popsim_bench
if [ -x "$bench" ]; then
  "$bench" --benchmark_list_tests >"$work/list"
else
  echo "note: $bench not built; benchmark names not checked" >&2
  : >"$work/list"
fi

export PYTHONDONTWRITEBYTECODE=1  # no __pycache__ in the source tree
POPSIM_SMOKE_WORK=$work POPSIM_SMOKE_LIST=$work/list PYTHONPATH=$root/tools \
  /usr/bin/python3 - <<'EOF'
import contextlib, io, json, os, sys
from pathlib import Path
import bench_suite as b

work = Path(os.environ["POPSIM_SMOKE_WORK"])
names = Path(os.environ["POPSIM_SMOKE_LIST"]).read_text().split()
failures = []

def check(condition, what):
    if not condition:
        failures.append(what)

def raises(call, what):
    try:
        call()
    except b.ProbeError:
        return
    failures.append(what + ": no ProbeError")

# Benchmarks of both plans are listed by popsim_bench (when it was built), the Python module's
# too; its rows carry its targets.
b.has_python = lambda build: True
python_targets = {r.target.text for r in b.make_rows(b.make_plan(False), "cpu", python=True)
                  if r.section.startswith("Python") and r.target}
check(python_targets == {"< 1 ms", "< 5%", "<= 1.2", "< 1.1"}, f"Python targets {python_targets}")
for quick in (False, True):
    for probe in b.make_probes(b.make_plan(quick), Path("build")):
        if probe.benchmark and names:
            check(any(n == probe.benchmark or n.startswith(probe.benchmark + "/") for n in names),
                  f"popsim_bench has no {probe.benchmark}")

# Google Benchmark JSON: units, repetitions (median), aggregates ignored, counters, errors.
def run(name, real, cpu, unit, **extra):
    return {"name": name, "run_type": "iteration", "real_time": real, "cpu_time": cpu,
            "time_unit": unit, "iterations": 1, **extra}
doc = {"context": {"library_build_type": "release"}, "benchmarks": [
    run("BM_X/1/iterations:1/real_time", 1.0, 0.5, "s", events=10.0),
    run("BM_X/1/iterations:1/real_time", 3.0, 1.5, "s", events=30.0),
    run("BM_X/1/iterations:1/real_time", 2.0, 1.0, "s", events=20.0),
    {"name": "BM_X/1/iterations:1/real_time_mean", "run_type": "aggregate", "real_time": 99.0,
     "cpu_time": 99.0, "time_unit": "s"},
    run("BM_X/10", 7.0, 7.0, "ms"), run("BM_Y", 250.0, 200.0, "ns")]}
x = b.parse_benchmark_json(json.dumps(doc), "BM_X/1")
check(x["real_s"] == 2.0 and x["cpu_s"] == 1.0 and x["events"] == 20.0, f"BM_X/1 read as {x}")
check(x["internal_repetitions"] == 3, "aggregate counted as a repetition")
y = b.parse_benchmark_json(json.dumps(doc), "BM_Y")
check(abs(y["cpu_s"] - 2e-7) < 1e-15, f"ns not converted: {y}")
raises(lambda: b.parse_benchmark_json(json.dumps(doc), "BM_Z"), "missing benchmark")
raises(lambda: b.parse_benchmark_json("not json", "BM_X"), "non-JSON output")
doc["benchmarks"][5]["error_occurred"] = True
raises(lambda: b.parse_benchmark_json(json.dumps(doc), "BM_Y"), "benchmark error")

# popsim simulate output: events, loop time, peak in transit (column y times N).
sim = work / "sim"
sim.mkdir()
(sim / "summary.json").write_text(json.dumps({"events": 400, "events_per_s": 200.0}))
(sim / "trajectory.csv").write_text("t,x1,y\n0,1,0\n1,0.7,0.25\n2,0.8,0.1\n")
s = b.parse_simulate_output(sim, 1000)
check(s["events"] == 400 and s["loop_wall_s"] == 2.0 and s["peak_in_transit"] == 250.0,
      f"simulate output read as {s}")
(sim / "trajectory.csv").write_text("t,x1\n0,1\n")
raises(lambda: b.parse_simulate_output(sim, 1000), "trajectory without column y")

# Rows: per-repetition values, median/min/max, target status, a failed probe's message.
rows = [b.Row("S", "rate", "M/s", 1e6, lambda v: v["p"]["n"] / v["p"]["t"],
              b.Target(">=", 20.0, ">= 20")),
        b.Row("S", "time", "ms", 1e-3, lambda v: v["p"]["t"], b.Target("<=", 5.0, "< 5")),
        b.Row("S", "later", "", 1.0, None)]
reps = [{"p": {"n": 3e7, "t": 1.0}}, {"p": {"n": 1e7, "t": 1.0}}, {"p": "exit 1: crashed"},
        {"p": {"n": 2.5e7, "t": 1.0}}]
b.fill_rows(rows, reps)
rate, spent, later = (b.row_summary(r) for r in rows)
check((rate["median"], rate["min"], rate["max"]) == (25.0, 10.0, 30.0), f"rate row {rate}")
check(rate["status"] == "met" and spent["status"] == "MISSED", "target status")
check(any("crashed" in e for e in rate["errors"]), "failed probe not reported")
check(later["status"] == "not yet", "row without a measurement")

# A report renders, and RESULTS.md keeps what is written around the generated part.
report = {"command": "tools/bench", "date": "today", "duration_s": 1.0, "repetitions": 4,
          "quick": False, "clock": "cpu", "machine": b.machine_info(),
          "compiler": {"path": "c++", "version": "", "build_type": "Release", "flags": "-O3"},
          "commit": {"commit": "0" * 40, "dirty": False},
          "load_average": {"before": [0.1, 0.2, 0.3], "after": [0.1, 0.2, 0.3]},
          "wall_over_cpu": 1.0, "rows": [rate, spent, later]}
(work / "results.json").write_text(json.dumps(report))
md = work / "RESULTS.md"
md.write_text("# Results\n\nHand-written analysis.\n")
for _ in range(2):  # the second time replaces the generated part, does not append another
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        b.main(["--from-json", str(work / "results.json"), "--write-results", "--markdown",
                str(md)])
text = md.read_text()
check(text.startswith("# Results\n\nHand-written analysis.\n"), "text before markers lost")
check(text.count(b.BEGIN_MARK) == 1 and text.count(b.END_MARK) == 1, "markers duplicated")
check("| rate | 25.0 | 10.0 | 30.0 | M/s | >= 20 | met |" in text, "table row not rendered")
check([b.number(x) for x in (3.004, 52.0, 0.9691, 124.0, 4415.2, None)]
      == ["3.00", "52.0", "0.969", "124", "4,415", "-"], "number format")
md.write_text(text.replace(b.END_MARK, b.END_MARK + "\nAfter the table.\n"))
with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
    b.main(["--from-json", str(work / "results.json"), "--write-results", "--markdown", str(md)])
check(md.read_text().split(b.END_MARK)[1].strip() == "After the table.", "text after markers lost")

for f in failures:
    print("FAIL:", f, file=sys.stderr)
sys.exit(1 if failures else 0)
EOF
echo "bench_smoke: ok"
