#!/usr/bin/env bash
# popsim tune-bench end to end on tools/scenarios/tuning/tiny_bench.toml: the tables, the summary, the
# curves and the figure are written; the numbers are consistent across them; the paper's
# Algorithm 1 does not reach the neighbourhood by t = 300 on RPS (reported as "> 300") while
# the fixed rate 0.2 does (at t ~ 205 in the mean field, docs/tuning.md). replicates_reached
# counts replicates out of R, the same in the CSV, the table and summary.json, and is 0 where the
# ensemble-mean path ends ten times the distance threshold away (the replicates of N = 2000
# scatter by a few hundredths around it: none can be inside).
set -euo pipefail
popsim=$(realpath "$1")
root=$(realpath "$2")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$popsim" tune-bench "$root/tools/scenarios/tuning/tiny_bench.toml" --out "$out" --threads 2 --quiet
for f in tune_bench.csv tune_bench.md summary.json curves.csv tune_bench.png; do
  [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
# 2 games x 2 policies x 2 modes, plus the header.
[ "$(wc -l <"$out/tune_bench.csv")" -eq 9 ] || { echo "tune_bench.csv has the wrong rows"; exit 1; }
grep -q '^rps,paper,meanfield,false,300,' "$out/tune_bench.csv" ||
  { echo "paper on rps should miss the neighbourhood by 300"; cat "$out/tune_bench.csv"; exit 1; }
grep -q '^rps,fixed-0.2,meanfield,true,' "$out/tune_bench.csv" ||
  { echo "fixed-0.2 on rps should reach it"; cat "$out/tune_bench.csv"; exit 1; }
grep -q '| rps | paper | > 300 |' "$out/tune_bench.md" || { echo "no lower bound in the md"; exit 1; }
python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["command"] == "tune-bench" and len(s["results"]) == 4, s
r = s["results"][1]
assert r["policy"] == "fixed-0.2" and r["meanfield"]["reached"], r
assert 150 < r["meanfield"]["t_reach"] < 260, r["meanfield"]
PY
python3 - "$out" <<'PY' || { echo "replicates_reached"; exit 1; }
import csv, json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
rows = {(r["game"], r["policy"]): r for r in csv.DictReader(open(sys.argv[1] + "/tune_bench.csv"))
        if r["mode"] == "agents"}
table = open(sys.argv[1] + "/tune_bench.md").read()
R, threshold = s["agents"]["replicates"], s["thresholds"]["distance"]
assert R == 2, s["agents"]
for result in s["results"]:
    agents, row = result["agents"], rows[(result["game"], result["policy"])]
    k = agents["replicates_reached"]
    assert isinstance(k, int) and 0 <= k <= R, result
    assert row["replicates_reached"] == str(k) and row["replicates"] == str(R), (row, k)
    assert f"| {k}/{R} |" in table, (result["game"], result["policy"], k)
    if agents["final_distance"] > 10 * threshold:
        assert k == 0, (result["game"], result["policy"], agents)
far = [r for r in s["results"] if r["agents"]["final_distance"] > 10 * threshold]
assert len(far) >= 2, "the bench no longer has a case far from the neighbourhood"
PY
# Same bench, same bytes on one thread (results do not depend on the thread count).
"$popsim" tune-bench "$root/tools/scenarios/tuning/tiny_bench.toml" --out "$out/one" --threads 1 --quiet --no-figures
cmp "$out/tune_bench.csv" "$out/one/tune_bench.csv"
echo "tune-bench: ok"
