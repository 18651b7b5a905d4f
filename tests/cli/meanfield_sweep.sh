#!/usr/bin/env bash
# popsim meanfield --sweep: one solve per point, in parallel over the points, each the bytes of
# the same solve run alone with --set and the same for any --threads; DIR/sweep.csv with every
# point's final quantities and metrics, recomputed here from the point's trajectory.csv; errors
# that name the point and the key, with nothing written.
# Usage: meanfield_sweep.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
sweep=(--sweep rate.lambda=0.25,1 --sweep protocol.rho=0.1,0.25)

"$popsim" meanfield "$scenario" "${sweep[@]}" --near 0.3,0.2 --out "$work/two" --threads 2 \
  >"$work/out"
grep -q "^popsim meanfield: 4 sweep points on" "$work/out" || fail "summary line: $(cat "$work/out")"
"$popsim" meanfield "$scenario" "${sweep[@]}" --near 0.3,0.2 --out "$work/one" --threads 1 --quiet
for point in rate.lambda=0.25/protocol.rho=0.1 rate.lambda=0.25/protocol.rho=0.25 \
             rate.lambda=1/protocol.rho=0.1 rate.lambda=1/protocol.rho=0.25; do
  cmp "$work/one/$point/trajectory.csv" "$work/two/$point/trajectory.csv" ||
    fail "$point: --threads 1 and 2 differ"
done
cmp "$work/one/sweep.csv" "$work/two/sweep.csv" || fail "sweep.csv: --threads 1 and 2 differ"
"$popsim" meanfield "$scenario" --set rate.lambda=1 --set protocol.rho=0.1 --out "$work/alone" \
  --quiet
cmp "$work/alone/trajectory.csv" "$work/two/rate.lambda=1/protocol.rho=0.1/trajectory.csv" ||
  fail "a sweep point differs from the same solve run alone"

python3 - "$work/two" <<'PY' || fail "sweep.csv and summary.json"
import csv, json, math, sys
top = sys.argv[1]
rows = list(csv.DictReader(open(top + "/sweep.csv")))
assert [r["folder"] for r in rows] == ["rate.lambda=0.25/protocol.rho=0.1",
                                       "rate.lambda=0.25/protocol.rho=0.25",
                                       "rate.lambda=1/protocol.rho=0.1",
                                       "rate.lambda=1/protocol.rho=0.25"], rows
header = list(rows[0])
assert header[:3] == ["rate.lambda", "protocol.rho", "folder"], header
assert header[-5:] == ["reached", "transit_average", "t_reach", "tail_amplitude",
                       "final_lambda"], header
reached_somewhere = False
for row in rows:
    folder = top + "/" + row["folder"]
    path = [{k: float(v) if v else math.nan for k, v in line.items()}
            for line in csv.DictReader(open(folder + "/trajectory.csv"))]
    last = path[-1]
    for q in ("x1", "x2", "x3", "y", "lambda", "dist_ne"):
        assert float(row[q + "_final"]) == last[q], (row["folder"], q)
    t = [p["t"] for p in path]
    horizon = t[-1]
    area = sum((t[k] - t[k - 1]) * (path[k]["y"] + path[k - 1]["y"]) / 2 for k in range(1, len(t)))
    assert math.isclose(float(row["transit_average"]), area / horizon, rel_tol=1e-9), row
    late = [p["dist_ne"] for p in path if p["t"] >= 0.75 * horizon - 1e-9]
    assert math.isclose(float(row["tail_amplitude"]), max(late) - min(late), rel_tol=1e-9), row
    # --near 0.3,0.2: the first output time from which every row is inside.
    inside = [p["dist_ne"] <= 0.3 and p["y"] <= 0.2 for p in path]
    first = next((k for k in range(len(path)) if all(inside[k:])), None)
    assert row["reached"] == ("true" if first is not None else "false"), row
    expected = t[first] if first is not None else horizon
    assert float(row["t_reach"]) == expected, (row, expected)
    reached_somewhere |= first is not None
    assert float(row["final_lambda"]) == float(row["rate.lambda"]), row
    summary = json.load(open(folder + "/summary.json"))
    assert summary["command"] == "meanfield", summary
    assert summary["sweep"] == {"rate.lambda": row["rate.lambda"],
                                "protocol.rho": row["protocol.rho"]}, summary["sweep"]
    metrics = summary["metrics"]
    assert metrics["near"] == {"distance": 0.3, "transit": 0.2} and metrics["tail"] == 0.25
    assert metrics["reached"] == (row["reached"] == "true"), metrics
    for name in ("transit_average", "t_reach", "tail_amplitude", "final_lambda"):
        assert metrics[name] == float(row[name]), (name, metrics, row)
assert reached_somewhere, "no point reaches --near 0.3,0.2: the test checks too little"
top_summary = json.load(open(top + "/summary.json"))
assert top_summary["command"] == "meanfield" and len(top_summary["points"]) == 4, top_summary
assert top_summary["threads_requested"] == 2, top_summary
PY

# Errors: exit 2, the point and the key named, nothing written.
status=0
"$popsim" meanfield "$scenario" --sweep protocol.rho=0.25,0.5 --out "$work/bad" 2>"$work/err" ||
  status=$?
[ "$status" -eq 2 ] || fail "an inadmissible point exited $status"
grep -q "key '--sweep': sweep point protocol.rho=0.5: key 'protocol.rho': 0.5 is not admissible" \
  "$work/err" || fail "inadmissible point: $(cat "$work/err")"
[ ! -e "$work/bad" ] || fail "a refused sweep wrote $work/bad"
status=0
"$popsim" meanfield "$scenario" --threads 2 --out "$work/bad" 2>"$work/err" || status=$?
[ "$status" -eq 2 ] && grep -q "key '--threads': applies to sweeps only" "$work/err" ||
  fail "--threads without --sweep: exit $status, $(cat "$work/err")"
status=0
"$popsim" meanfield "$scenario" --sweep rate.lambda=1 --tail 2 --out "$work/bad" 2>"$work/err" ||
  status=$?
[ "$status" -eq 2 ] && grep -q "key '--tail': expected a number in (0, 1\]" "$work/err" ||
  fail "--tail 2: exit $status, $(cat "$work/err")"
[ ! -e "$work/bad" ] || fail "a refused command wrote $work/bad"
echo "meanfield sweep: ok"
