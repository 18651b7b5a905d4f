#!/usr/bin/env bash
# popsim check --sweep: the analysis of every point, contractivity and admissibility mapped over
# parameters: a point that a command would refuse (an inadmissible rho) is reported with the
# reason, exit 0; a point that cannot be analysed (a negative delay) is an error naming it.
# Usage: check_sweep.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
sweep=(--sweep game.b=0.5,2 --sweep protocol.rho=0.25,0.5)

"$popsim" check "$scenario" "${sweep[@]}" --json >"$work/check.json"
python3 - "$work/check.json" <<'PY' || fail "check --sweep --json"
import json, sys
report = json.load(open(sys.argv[1]))
points = report["points"]
assert [p["sweep"] for p in points] == [
    {"game.b": b, "protocol.rho": rho} for b in ("0.5", "2") for rho in ("0.25", "0.5")], points
# RPS with b < a is not contractive, b > a is (the paper's b = 2: eigenvalue -1/2); the largest
# admissible rho of Smith, exact for linear games, is 0.4 for b = 0.5 and 0.25 for b = 2 (as
# each point checked alone with --set says).
expected = {("0.5", "0.25"): (False, 0.4, True), ("0.5", "0.5"): (False, 0.4, False),
            ("2", "0.25"): (True, 0.25, True), ("2", "0.5"): (True, 0.25, False)}
for p in points:
    contractive, rho_max, admissible = expected[(p["sweep"]["game.b"], p["sweep"]["protocol.rho"])]
    check = p["check"]
    assert check["contractive"] is contractive, p
    assert abs(check["rho_max"] - rho_max) < 1e-12, p
    assert check["rho_admissible"] is admissible and p["accepted"] is admissible, p
    assert check["protocol"]["rho"] == float(p["sweep"]["protocol.rho"]), p
    if admissible:
        assert p["refused"] is None, p
    else:
        assert p["refused"]["key"] == "protocol.rho", p
        assert "not admissible" in p["refused"]["message"], p
PY

"$popsim" check "$scenario" "${sweep[@]}" >"$work/out"
[ "$(head -1 "$work/out")" = "popsim check: fig1 ($scenario), 4 sweep points" ] ||
  fail "first line: $(head -1 "$work/out")"
[ "$(wc -l <"$work/out")" -eq 5 ] || fail "not one line per point: $(cat "$work/out")"
grep -q "^  game.b=2/protocol.rho=0.5: contractive yes .* NOT admissible.*; refused: protocol.rho" \
  "$work/out" || fail "the refused point: $(cat "$work/out")"
grep -q "^  game.b=0.5/protocol.rho=0.25: contractive no .* admissible, 1 equilibrium$" \
  "$work/out" || fail "an accepted point: $(cat "$work/out")"

status=0
"$popsim" check "$scenario" --sweep delays.scale=1,-1 2>"$work/err" >/dev/null || status=$?
[ "$status" -eq 2 ] || fail "a negative delay exited $status"
grep -q "key '--sweep': sweep point delays.scale=-1: key 'delays.scale': must be >= 0" \
  "$work/err" ||
  fail "a negative delay: $(cat "$work/err")"
echo "check sweep: ok"
