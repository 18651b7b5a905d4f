#!/usr/bin/env bash
# popsim tune-bench end to end on tools/scenarios/tuning/tiny_bench.toml: the tables, the summary, the
# curves and the figure are written; the numbers are consistent across them; the paper's
# Algorithm 1 does not reach the neighbourhood by t = 300 on RPS (reported as "> 300") while
# the fixed rate 0.2 does (at t ~ 205 in the mean field, docs/tuning.md).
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
assert 0 <= r["agents"]["replicates_reached"] <= 2
PY
# Same bench, same bytes on one thread (results do not depend on the thread count).
"$popsim" tune-bench "$root/tools/scenarios/tuning/tiny_bench.toml" --out "$out/one" --threads 1 --quiet --no-figures
cmp "$out/tune_bench.csv" "$out/one/tune_bench.csv"
echo "tune-bench: ok"
