#!/usr/bin/env bash
# agents.method = "tau-leap" through the command line: simulate writes the usual files (and
# 10^12 agents cost no more than 10^6), validate --method tau-leap runs and says so in
# summary.json, ensemble accepts the method, and a tau that does not divide the output step is a
# usage error (exit 2, message naming agents.tau) that writes nothing.
# Usage: tau_leap.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
leap=(--set 'agents.method="tau-leap"' --set agents.tau=0.01 --set time.horizon=10)

"$popsim" simulate "$scenario" "${leap[@]}" --set agents.N=1000000000000 --out "$work/s" --quiet \
  || fail "simulate exited $?"
[ -s "$work/s/trajectory.csv" ] || fail "no trajectory.csv"
[ "$(wc -l < "$work/s/trajectory.csv")" -eq 102 ] || fail "trajectory.csv rows"
python3 - "$work/s" <<'PY' || fail "summary.json / trajectory.csv"
import csv, json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
assert s["command"] == "simulate" and s["method"] == "tau-leap" and s["N"] == 10**12, s
assert s["events"] > 10**10, s["events"]  # agents departed + arrived, not leaps
# A leap moves many agents: its speed is in leaps, 10 / 0.01 of them.
assert s["leaps"] == 1000 and s["agents_moved"] == s["events"] and s["leaps_per_s"] > 0, s
for row in csv.DictReader(open(sys.argv[1] + "/trajectory.csv")):
    total = sum(float(row[f"x{i}"]) + float(row[f"y{i}"]) for i in (1, 2, 3))
    assert abs(total - 1.0) < 1e-12, (row["t"], total)
PY

# Same seed, same bytes; the line printed counts leaps.
"$popsim" simulate "$scenario" "${leap[@]}" --out "$work/s2" > "$work/s2.out"
grep -q "1000 leaps in .* leaps/s), [0-9]* agents moved" "$work/s2.out" ||
  fail "simulate's line: $(cat "$work/s2.out")"
grep -q "events/s" "$work/s2.out" && fail "tau-leap reports events/s: $(cat "$work/s2.out")"
"$popsim" simulate "$scenario" "${leap[@]}" --out "$work/s3" --quiet
cmp -s "$work/s2/trajectory.csv" "$work/s3/trajectory.csv" || fail "not reproducible"

status=0
"$popsim" validate "$scenario" --set time.horizon=5 --set agents.tau=0.01 --method tau-leap \
  --N 1000,10000,100000 --replicates 8 --threads 2 --out "$work/v" --quiet || status=$?
[ "$status" -eq 0 ] || [ "$status" -eq 1 ] || [ "$status" -eq 4 ] || fail "validate exited $status"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['method']=='tau-leap', s" \
  "$work/v/summary.json" || fail "validate summary.json method"

"$popsim" ensemble "$scenario" "${leap[@]}" --replicates 4 --threads 2 --out "$work/e" --quiet \
  || fail "ensemble exited $?"
[ -s "$work/e/ensemble.csv" ] || fail "no ensemble.csv"

status=0
"$popsim" simulate "$scenario" "${leap[@]}" --set agents.tau=0.003 --out "$work/bad" \
  2> "$work/err" || status=$?
[ "$status" -eq 2 ] || fail "bad tau exited $status, expected 2"
grep -q "agents.tau" "$work/err" || fail "message does not name agents.tau: $(cat "$work/err")"
status=0
"$popsim" validate "$scenario" --method gillespie --out "$work/bad" 2> /dev/null || status=$?
[ "$status" -eq 2 ] || fail "validate --method gillespie exited $status, expected 2"
[ -e "$work/bad" ] && fail "a rejected run wrote output"
echo "tau leap: ok"
