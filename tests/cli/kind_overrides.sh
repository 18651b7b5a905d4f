#!/usr/bin/env bash
# Kinds switched from the command line: --set protocol.kind=logit on a file that sets
# protocol.rho runs, with a one-line note naming the dropped key (printed once, also by run);
# --unset removes a key; --sweep sweeps a kind, one point per protocol.
# Usage: kind_overrides.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
small=(--set agents.N=300 --set time.horizon=2 --set time.output_step=0.5)

"$popsim" check "$scenario" --set protocol.kind=logit > "$work/check.out" 2> "$work/check.err" ||
  fail "check with protocol.kind=logit exited $?: $(cat "$work/check.err")"
grep -q "protocol     logit, eta = 0.1" "$work/check.out" || fail "not logit: $(cat "$work/check.out")"
[ "$(wc -l < "$work/check.err")" -eq 1 ] || fail "not one note: $(cat "$work/check.err")"
grep -q "^popsim: note: protocol.kind = \"logit\" drops the file's protocol.rho (.*fig1.toml:14), which logit does not use$" \
  "$work/check.err" || fail "note: $(cat "$work/check.err")"
"$popsim" check "$scenario" --set protocol.kind=logit --quiet 2> "$work/quiet.err"
[ -s "$work/quiet.err" ] && fail "a note with --quiet: $(cat "$work/quiet.err")"

"$popsim" meanfield "$scenario" "${small[@]}" --set delays.kind=none --out "$work/none" --quiet ||
  fail "delays.kind=none with delays.scale in the file exited $?"
"$popsim" check "$scenario" --unset protocol.rho --json | grep -q '"rho": 0.25' ||
  fail "--unset protocol.rho did not fall back to the default"
status=0
"$popsim" check "$scenario" --unset protocol.eta 2> "$work/unset.err" || status=$?
[ "$status" -eq 2 ] && grep -q "key '--unset protocol.eta': the scenario has no such key" \
  "$work/unset.err" || fail "--unset of a missing key: exit $status, $(cat "$work/unset.err")"

# One point per protocol; bnn and pairwise keep rho, logit drops it (one note for the sweep).
"$popsim" ensemble "$scenario" "${small[@]}" --replicates 2 --threads 2 \
  --sweep protocol.kind=smith,bnn,logit,pairwise --out "$work/sweep" 2> "$work/sweep.err" \
  > /dev/null || fail "sweep over protocol.kind exited $?: $(cat "$work/sweep.err")"
[ "$(grep -c "drops the file's protocol.rho" "$work/sweep.err")" -eq 1 ] ||
  fail "sweep notes: $(cat "$work/sweep.err")"
python3 - "$work/sweep" <<'PY' || fail "sweep.csv"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/sweep.csv")))
assert [r["protocol.kind"] for r in rows] == ["smith", "bnn", "logit", "pairwise"], rows
for r in rows:
    s = json.load(open(f"{sys.argv[1]}/{r['folder']}/summary.json"))
    assert s["sweep"] == {"protocol.kind": r["protocol.kind"]}, s
PY
echo "kind overrides: ok"
