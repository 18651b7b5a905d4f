#!/usr/bin/env bash
# Kill and resume: an ensemble (with a sweep) and a validation are SIGKILLed once some
# replicates are in DIR/.checkpoint, resumed with --resume, and their final files compared
# byte for byte with an uninterrupted run. Also: SIGINT exits 130 keeping the checkpoint, a
# rerun without --resume is refused (exit 2), another plan is refused, and the checkpoint is
# gone after a successful run.
# Usage: resume_kill.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"

# Replicates of ~0.15 s each on one thread: long enough to be caught mid-way, short in total.
ens=(--set agents.N=200000 --set time.horizon=20 --set time.output_step=0.5 --seed 5 --quiet)
val=(--set time.horizon=20 --set time.output_step=0.5 --N 20000,200000 --replicates 8 --seed 6 --quiet)

# Waits until DIR/.checkpoint/replicates.log holds at least $2 bytes (10 s at most).
wait_for_log() {
  local log="$1/.checkpoint/replicates.log"
  for _ in $(seq 200); do
    [ -f "$log" ] && [ "$(stat -c %s "$log")" -ge "$2" ] && return 0
    sleep 0.05
  done
  fail "no checkpoint records in $1 after 10 s"
}
# Bytes of one record: 48 bytes of header and counts, 41 rows of (t, 3 x, 3 y, lambda).
record=$((48 + 41 * 8 * 8))

# Starts popsim in the background, waits for 3 records, sends signal $1; sets $status.
interrupt_after_records() {
  local sig=$1 out=$2; shift 2
  "$popsim" "$@" --out "$out" --threads 1 2> "$out.err" &
  local pid=$!; pids+=("$pid")
  wait_for_log "$out" $((3 * record))
  kill "-$sig" "$pid" 2>/dev/null || true
  status=0; wait "$pid" || status=$?
}

# --- ensemble with a sweep: SIGKILL, resume ---------------------------------------------
sweep=(--sweep rate.lambda=0.5,1 --replicates 6)
"$popsim" ensemble "$scenario" "${ens[@]}" "${sweep[@]}" --out "$work/ens_ref" --threads 2
[ -e "$work/ens_ref/.checkpoint" ] && fail "checkpoint left after a finished run"
interrupt_after_records KILL "$work/ens" ensemble "$scenario" "${ens[@]}" "${sweep[@]}"
[ "$status" -eq 137 ] || fail "SIGKILLed ensemble exited $status (finished before the kill?)"
[ -e "$work/ens/sweep.csv" ] && fail "a killed run wrote sweep.csv"
"$popsim" ensemble "$scenario" "${ens[@]}" "${sweep[@]}" --out "$work/ens" --threads 2 --resume
for f in sweep.csv rate.lambda=0.5/ensemble.csv rate.lambda=1/ensemble.csv; do
  cmp "$work/ens_ref/$f" "$work/ens/$f" || fail "resumed ensemble: $f differs"
done
[ -e "$work/ens/.checkpoint" ] && fail "checkpoint left after the resumed run"
grep -q '"events"' "$work/ens/summary.json" || fail "summary.json"
python3 - "$work" <<'PY' || fail "events differ after resume"
import json, sys
a = json.load(open(sys.argv[1] + "/ens_ref/summary.json"))
b = json.load(open(sys.argv[1] + "/ens/summary.json"))
assert a["events"] == b["events"], (a["events"], b["events"])
PY

# --- ensemble: SIGINT -> 130, refused without --resume, another plan refused, resume -----
one=(--replicates 8 --set rate.lambda=1)
"$popsim" ensemble "$scenario" "${ens[@]}" "${one[@]}" --out "$work/int_ref" --threads 2
interrupt_after_records INT "$work/int" ensemble "$scenario" "${ens[@]}" "${one[@]}"
[ "$status" -eq 130 ] || fail "SIGINT exited $status, expected 130"
grep -q -- "--resume" "$work/int.err" || fail "the interrupt message does not mention --resume"
[ -s "$work/int/.checkpoint/replicates.log" ] || fail "SIGINT lost the checkpoint"
status=0; "$popsim" ensemble "$scenario" "${ens[@]}" "${one[@]}" --out "$work/int" 2> "$work/err" || status=$?
[ "$status" -eq 2 ] && grep -q -- "--resume" "$work/err" || fail "rerun without --resume: $status $(cat "$work/err")"
status=0; "$popsim" ensemble "$scenario" "${ens[@]}" --replicates 9 --out "$work/int" --resume 2> "$work/err" || status=$?
[ "$status" -eq 2 ] && grep -q "differs in" "$work/err" || fail "another plan accepted: $status $(cat "$work/err")"
"$popsim" ensemble "$scenario" "${ens[@]}" "${one[@]}" --out "$work/int" --resume
cmp "$work/int_ref/ensemble.csv" "$work/int/ensemble.csv" || fail "ensemble.csv after SIGINT + resume"

# --- validate: SIGKILL, resume ----------------------------------------------------------
ref_status=0; "$popsim" validate "$scenario" "${val[@]}" --out "$work/val_ref" --threads 2 || ref_status=$?
interrupt_after_records KILL "$work/val" validate "$scenario" "${val[@]}"
[ "$status" -eq 137 ] || fail "SIGKILLed validate exited $status"
res_status=0; "$popsim" validate "$scenario" "${val[@]}" --out "$work/val" --resume || res_status=$?
[ "$res_status" -eq "$ref_status" ] || fail "validate exit $res_status after resume, $ref_status before"
cmp "$work/val_ref/validation.csv" "$work/val/validation.csv" || fail "validation.csv differs"
[ -e "$work/val/.checkpoint" ] && fail "checkpoint left after the resumed validate"
echo "resume after kill: ok"
