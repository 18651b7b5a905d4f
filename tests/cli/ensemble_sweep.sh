#!/usr/bin/env bash
# popsim ensemble --sweep: one ensemble per point of the cartesian product, DIR/sweep.csv
# indexing them; a point gives the same bytes as the same ensemble run alone with --set.
# Usage: ensemble_sweep.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
# The paper's Figure 1 scenario, made small and fast.
small=(--set agents.N=300 --set agents.seed=5 --set time.horizon=3 --set time.output_step=0.5 --set ensemble.replicates=6)

"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/sweep" --threads 2 --quiet \
  --sweep agents.N=200,400 --sweep rate.lambda=0.5,1.5
for point in agents.N=200/rate.lambda=0.5 agents.N=200/rate.lambda=1.5 \
             agents.N=400/rate.lambda=0.5 agents.N=400/rate.lambda=1.5; do
  [ -s "$work/sweep/$point/ensemble.csv" ] || fail "no $point/ensemble.csv"
  [ -s "$work/sweep/$point/summary.json" ] || fail "no $point/summary.json"
done
[ "$(wc -l < "$work/sweep/sweep.csv")" -eq 5 ] || fail "sweep.csv has $(wc -l < "$work/sweep/sweep.csv") lines"
head -1 "$work/sweep/sweep.csv" | grep -q '^agents.N,rate.lambda,folder,replicates,x1_final_mean,x1_final_sd,' \
  || fail "sweep.csv header: $(head -1 "$work/sweep/sweep.csv")"
sed -n 2p "$work/sweep/sweep.csv" | grep -q '^200,0.5,agents.N=200/rate.lambda=0.5,6,' || fail "first point"
sed -n 5p "$work/sweep/sweep.csv" | grep -q '^400,1.5,agents.N=400/rate.lambda=1.5,6,' || fail "last point"

"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/alone" --threads 1 --quiet \
  --set agents.N=400 --set rate.lambda=1.5
cmp "$work/alone/ensemble.csv" "$work/sweep/agents.N=400/rate.lambda=1.5/ensemble.csv" \
  || fail "the sweep point differs from the same ensemble run alone"
python3 - "$work" <<'PY' || fail "summary.json"
import json, sys
top = json.load(open(sys.argv[1] + "/sweep/summary.json"))
assert top["command"] == "ensemble" and len(top["points"]) == 4, top
point = json.load(open(sys.argv[1] + "/sweep/agents.N=400/rate.lambda=1.5/summary.json"))
assert point["N"] == 400 and point["sweep"] == {"agents.N": "400", "rate.lambda": "1.5"}, point
PY

status=0; "$popsim" ensemble "$scenario" "${small[@]}" --out "$work/bad" --sweep agents.N=1,,2 2>"$work/err" || status=$?
[ "$status" -eq 2 ] || fail "bad --sweep exited $status"
grep -q -- '--sweep' "$work/err" || fail "message does not name --sweep: $(cat "$work/err")"
status=0; "$popsim" ensemble "$scenario" "${small[@]}" --out "$work/bad" --sweep no.such_key=1,2 2>/dev/null || status=$?
[ "$status" -eq 2 ] || fail "unknown sweep key exited $status"
echo "ensemble sweep: ok"
