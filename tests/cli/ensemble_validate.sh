#!/usr/bin/env bash
# popsim validate: validation.csv and summary.json have the documented shape, the exit status
# agrees with the verdict (0 pass, 1 fail, 4 inconclusive), two replicates of sizes 10% apart
# are inconclusive, and bad sizes are usage errors. (Whether fig1 passes is the acceptance run
# of the README's example; this test uses small N to stay fast.)
# Usage: ensemble_validate.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
# The paper's Figure 1 scenario, made small and fast.
small=(--set agents.seed=2 --set time.horizon=5 --set time.output_step=0.1)

status=0
"$popsim" validate "$scenario" "${small[@]}" --out "$work/v" --N 200,800,3200 --replicates 8 --threads 2 \
  > "$work/out" || status=$?
[ "$status" -eq 0 ] || [ "$status" -eq 1 ] || [ "$status" -eq 4 ] || fail "exit status $status"
head -1 "$work/v/validation.csv" | grep -qx 'N,replicates,sup_error_mean,sup_error_ci95,mean_path_error' \
  || fail "validation.csv header"
[ "$(wc -l < "$work/v/validation.csv")" -eq 4 ] || fail "validation.csv rows"
grep -q 'slope of log error vs log N' "$work/out" || fail "no table on stdout"
python3 - "$work" "$status" <<'PY' || fail "summary.json"
import json, sys
s = json.load(open(sys.argv[1] + "/v/summary.json"))
assert s["command"] == "validate" and s["N"] == [200, 800, 3200], s
assert len(s["sup_error_mean"]) == 3 and isinstance(s["slope"], float), s
assert s["pass"] == (sys.argv[2] == "0"), (s["pass"], sys.argv[2])
verdicts = {"0": "pass", "1": "fail", "4": "inconclusive"}
assert s["verdict"] == verdicts[sys.argv[2]], (s["verdict"], sys.argv[2])
low, high = s["slope_ci"]
assert low < s["slope"] < high, s
PY

# Two replicates at sizes 10% apart cannot tell: exit 4, and popsim says why.
status=0
"$popsim" validate "$scenario" "${small[@]}" --out "$work/few" --N 1000,1100 --replicates 2 \
  > "$work/few.out" || status=$?
[ "$status" -eq 4 ] || fail "two replicates: exit $status, expected 4 (inconclusive)"
grep -q "^INCONCLUSIVE: .*more replicates" "$work/few.out" || fail "$(cat "$work/few.out")"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['verdict']=='inconclusive' and not s['pass'], s" \
  "$work/few/summary.json" || fail "summary.json of the inconclusive run"

for bad in "--N 1000" "--N 1000,1000" "--N 0,10" "--replicates 1"; do
  status=0; "$popsim" validate "$scenario" "${small[@]}" --out "$work/bad" $bad 2>/dev/null || status=$?
  [ "$status" -eq 2 ] || fail "validate $bad exited $status, expected 2"
done
[ -e "$work/bad" ] && fail "a rejected run wrote output"
echo "ensemble validate: ok"
