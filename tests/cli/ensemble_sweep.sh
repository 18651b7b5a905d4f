#!/usr/bin/env bash
# popsim ensemble --sweep: one ensemble per point of the cartesian product, DIR/sweep.csv
# indexing them with the final means and sds and the metrics of each point (transit average,
# t_reach, tail amplitude, final lambda: mean, sd, ci95 over the replicates, recomputed here from
# the point's ensemble.csv where the mean over replicates is linear); a point's ensemble.csv
# carries its values and otherwise has the bytes of the same ensemble run alone with --set.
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
point_csv="$work/sweep/agents.N=400/rate.lambda=1.5/ensemble.csv"
head -1 "$point_csv" | grep -qx 'agents.N,rate.lambda,t,quantity,mean,sd,q05,q50,q95' ||
  fail "a point's ensemble.csv header: $(head -1 "$point_csv")"
[ "$(cut -d, -f1,2 "$point_csv" | tail -n +2 | sort -u)" = "400,1.5" ] ||
  fail "a point's ensemble.csv does not hold its values on every line"
cmp "$work/alone/ensemble.csv" <(cut -d, -f3- "$point_csv") \
  || fail "the sweep point differs from the same ensemble run alone"
python3 - "$work" <<'PY' || fail "summary.json"
import json, sys
top = json.load(open(sys.argv[1] + "/sweep/summary.json"))
assert top["command"] == "ensemble" and len(top["points"]) == 4, top
point = json.load(open(sys.argv[1] + "/sweep/agents.N=400/rate.lambda=1.5/summary.json"))
assert point["N"] == 400 and point["sweep"] == {"agents.N": "400", "rate.lambda": "1.5"}, point
metrics = point["metrics"]
assert metrics["tail"] == 0.25 and metrics["near"] == {"distance": 0.01, "transit": 0.001}, metrics
assert metrics["paths"] == 6 and 0 <= metrics["reached"] <= 6, metrics
assert metrics["final_lambda"] == {"mean": 1.5, "sd": 0.0, "ci95": 0.0}, metrics
PY

# The metrics columns of sweep.csv, against what the points' own files say.
python3 - "$work/sweep" <<'PY' || fail "sweep.csv metrics"
import csv, json, math, sys
from collections import defaultdict
top = sys.argv[1]
rows = list(csv.DictReader(open(top + "/sweep.csv")))
metrics = ("transit_average", "t_reach", "tail_amplitude", "final_lambda")
for name in metrics:
    for stat in ("mean", "sd", "ci95"):
        assert f"{name}_{stat}" in rows[0], f"no column {name}_{stat}"
for row in rows:
    folder = top + "/" + row["folder"]
    mean_y = {}
    for line in csv.DictReader(open(folder + "/ensemble.csv")):
        if line["quantity"] == "y":
            mean_y[float(line["t"])] = float(line["mean"])
    t = sorted(mean_y)
    # The time average of each replicate's transit share, averaged, is the time average of the
    # mean share: trapezoids over the output grid, divided by the horizon.
    area = sum((t[k] - t[k - 1]) * (mean_y[t[k]] + mean_y[t[k - 1]]) / 2 for k in range(1, len(t)))
    expected = area / (t[-1] - t[0])
    got = float(row["transit_average_mean"])
    assert math.isclose(got, expected, rel_tol=1e-12), (row["folder"], got, expected)
    assert float(row["transit_average_sd"]) > 0 and float(row["transit_average_ci95"]) > 0, row
    assert float(row["final_lambda_mean"]) == float(row["rate.lambda"]), row
    assert float(row["final_lambda_sd"]) == 0, row
    reached = int(row["reached"])
    assert 0 <= reached <= int(row["replicates"]), row
    # t_reach is the horizon for a replicate that never reaches: never above it.
    assert 0 <= float(row["t_reach_mean"]) <= 3, row
    if reached == 0:
        assert float(row["t_reach_mean"]) == 3 and float(row["t_reach_sd"]) == 0, row
    assert float(row["tail_amplitude_mean"]) > 0, row
    summary = json.load(open(folder + "/summary.json"))["metrics"]
    for name in metrics:
        for stat in ("mean", "sd", "ci95"):
            assert summary[name][stat] == float(row[f"{name}_{stat}"]), (name, stat, row)
PY

# --tail and --near change the metrics only: the points' ensembles are the same bytes.
"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/tail" --threads 2 --quiet \
  --sweep agents.N=200,400 --sweep rate.lambda=0.5,1.5 --tail 1 --near 1,1
cmp "$work/tail/agents.N=400/rate.lambda=1.5/ensemble.csv" "$point_csv" ||
  fail "--tail changed a point's ensemble"
python3 - "$work" <<'PY' || fail "--tail 1 --near 1,1"
import csv, sys
for quarter, whole in zip(csv.DictReader(open(sys.argv[1] + "/sweep/sweep.csv")),
                          csv.DictReader(open(sys.argv[1] + "/tail/sweep.csv"))):
    # The whole horizon holds the last quarter; a neighbourhood of distance 1 holds every
    # state and a share in transit of 1 every share: reached from t = 0.
    assert float(whole["tail_amplitude_mean"]) >= float(quarter["tail_amplitude_mean"]), whole
    assert whole["reached"] == whole["replicates"] and float(whole["t_reach_mean"]) == 0, whole
PY
for bad in "--tail 0" "--tail 1.5" "--tail x" "--near 0.01" "--near 0.01,-1"; do
  status=0
  # shellcheck disable=SC2086
  "$popsim" ensemble "$scenario" "${small[@]}" --out "$work/bad" --sweep agents.N=200,400 $bad \
    2>"$work/err" || status=$?
  [ "$status" -eq 2 ] || fail "$bad exited $status"
  grep -q "key '${bad%% *}': expected" "$work/err" || fail "$bad: $(cat "$work/err")"
done
status=0
"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/bad" --tail 0.5 2>"$work/err" || status=$?
[ "$status" -eq 2 ] && grep -q "applies to sweeps only" "$work/err" ||
  fail "--tail without --sweep: exit $status, $(cat "$work/err")"

status=0; "$popsim" ensemble "$scenario" "${small[@]}" --out "$work/bad" --sweep agents.N=1,,2 2>"$work/err" || status=$?
[ "$status" -eq 2 ] || fail "bad --sweep exited $status"
grep -q -- '--sweep' "$work/err" || fail "message does not name --sweep: $(cat "$work/err")"
status=0; "$popsim" ensemble "$scenario" "${small[@]}" --out "$work/bad" --sweep no.such_key=1,2 2>/dev/null || status=$?
[ "$status" -eq 2 ] || fail "unknown sweep key exited $status"
echo "ensemble sweep: ok"
