#!/usr/bin/env bash
# popsim ensemble: ensemble.csv is the same bytes on 1 and 2 threads, the seed matters, a run
# whose stderr is not a terminal prints no progress bar, more threads than cores are cut down to
# the cores (summary.json records both numbers, popsim says so once, oneTBB says nothing), and
# one replicate has no sd (an empty field, not 0).
# Usage: ensemble_determinism.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
# The paper's Figure 1 scenario, made small and fast.
small=(--set agents.N=500 --set agents.seed=3 --set time.horizon=4 --set time.output_step=0.5 --set ensemble.replicates=12)

"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/one" --threads 1 2> "$work/one.err"
"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/two" --threads 2 2> "$work/two.err"
cmp "$work/one/ensemble.csv" "$work/two/ensemble.csv" || fail "1 and 2 threads differ"
[ -s "$work/one.err" ] && fail "output on stderr that is not a terminal: $(cat "$work/one.err")"

head -1 "$work/one/ensemble.csv" | grep -qx 't,quantity,mean,sd,q05,q50,q95' || fail "header"
# 9 output times x 10 quantities + header.
[ "$(wc -l < "$work/one/ensemble.csv")" -eq 91 ] || fail "row count $(wc -l < "$work/one/ensemble.csv")"
python3 - "$work" <<'PY' || fail "summary.json"
import json, sys
one = json.load(open(sys.argv[1] + "/one/summary.json"))
two = json.load(open(sys.argv[1] + "/two/summary.json"))
assert one["command"] == "ensemble" and one["replicates"] == 12 and one["seed"] == 3, one
assert one["threads"] == 1 and two["threads"] == 2, (one, two)
PY

"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/seed" --threads 2 --seed 4 --quiet
cmp -s "$work/one/ensemble.csv" "$work/seed/ensemble.csv" && fail "--seed 4 gave seed 3's bytes"
"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/fewer" --replicates 5 --quiet
grep -q '"replicates": 5' "$work/fewer/summary.json" || fail "--replicates 5"

cores=$(nproc)
"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/many" --threads 1000 2> "$work/many.err"
cmp "$work/one/ensemble.csv" "$work/many/ensemble.csv" || fail "--threads 1000 changed the bytes"
grep -q "TBB" "$work/many.err" && fail "oneTBB's own warning: $(cat "$work/many.err")"
[ "$(grep -c "^popsim: note: --threads 1000 asks for more threads than the $cores core" \
  "$work/many.err")" -eq 1 ] || fail "no single note about --threads 1000: $(cat "$work/many.err")"
python3 - "$work/many/summary.json" "$cores" <<'PY' || fail "summary.json threads"
import json, sys
s, cores = json.load(open(sys.argv[1])), int(sys.argv[2])
assert s["threads"] == min(cores, 1000) and s["threads_requested"] == 1000, s
PY

"$popsim" ensemble "$scenario" "${small[@]}" --out "$work/single" --replicates 1 --quiet
python3 - "$work/single/ensemble.csv" <<'PY' || fail "one replicate: sd should be empty"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows and all(r["sd"] == "" for r in rows), [r for r in rows if r["sd"] != ""][:3]
# The quantiles of one value are that value.
assert all(r["q05"] == r["q50"] == r["q95"] == r["mean"] for r in rows), rows[:3]
PY

status=0; "$popsim" ensemble "$scenario" "${small[@]}" --out "$work/bad" --threads 0 2>/dev/null || status=$?
[ "$status" -eq 2 ] || fail "--threads 0 exited $status, expected 2"
[ -e "$work/bad" ] && fail "a failed run wrote output"
echo "ensemble determinism: ok"
