#!/usr/bin/env bash
# popsim run does not redo finished parts: run again, every part is reported done and no file is
# rewritten; interrupted during the validation, the next run skips the finished mean field,
# ensemble and replicate 0, resumes the validation and ends with the bytes of an uninterrupted
# run; a part whose files changed, or whose plan changed (another --seed, for the seeded
# parts), runs again.
# Usage: run_stages.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
# The validation's replicates take ~0.1 s each on one thread: long enough to be interrupted.
small=(--set agents.N=3000 --set time.horizon=20 --set time.output_step=0.5
       --set ensemble.replicates=4 --set validate.N=[2000,200000] --set validate.replicates=6
       --no-figures --threads 1)

# Files of the parts written after the marker file was.
newer_than() { find "$1"/meanfield "$1"/ensemble "$1"/validate -type f -newer "$2"; }

status=0; "$popsim" run "$scenario" "${small[@]}" --out "$work/ref" --quiet || status=$?
[ "$status" -le 1 ] || [ "$status" -eq 4 ] || fail "reference run exited $status"
touch "$work/marker"; sleep 1.1  # mtimes have a resolution of up to a second
rerun=0; "$popsim" run "$scenario" "${small[@]}" --out "$work/ref" > "$work/again.out" || rerun=$?
[ "$rerun" -eq "$status" ] || fail "the rerun exited $rerun, the first run $status"
for part in meanfield ensemble replicate0 validate; do
  grep -q "^run: $part is done (.*), not run again$" "$work/again.out" ||
    fail "$part was not reported done: $(cat "$work/again.out")"
done
[ -z "$(newer_than "$work/ref" "$work/marker")" ] ||
  fail "the rerun rewrote: $(newer_than "$work/ref" "$work/marker")"

# Interrupted (SIGINT) once the validation has checkpointed a replicate.
"$popsim" run "$scenario" "${small[@]}" --out "$work/cut" --quiet 2> "$work/cut.err" &
pid=$!; pids+=("$pid")
log="$work/cut/validate/.checkpoint/replicates.log"
for _ in $(seq 400); do [ -s "$log" ] && break; sleep 0.05; done
[ -s "$log" ] || fail "the validation checkpointed nothing in 20 s"
kill -INT "$pid"
cut=0; wait "$pid" || cut=$?
[ "$cut" -eq 130 ] || fail "the interrupted run exited $cut, expected 130"
[ -e "$work/cut/validate/validation.csv" ] && fail "the interrupted validation wrote its files"
touch "$work/marker"; sleep 1.1
resumed=0; "$popsim" run "$scenario" "${small[@]}" --out "$work/cut" > "$work/resumed.out" ||
  resumed=$?
[ "$resumed" -eq "$status" ] || fail "the resumed run exited $resumed, the reference $status"
for part in meanfield ensemble replicate0; do
  grep -q "^run: $part is done" "$work/resumed.out" || fail "$part ran again after the interruption"
done
grep -q "^run: validate is done" "$work/resumed.out" && fail "validate reported done, was not"
[ -z "$(find "$work/cut/meanfield" "$work/cut/ensemble" -type f -newer "$work/marker")" ] ||
  fail "finished parts were rewritten after the interruption"
for f in meanfield/trajectory.csv ensemble/ensemble.csv ensemble/replicate0/trajectory.csv \
         validate/validation.csv; do
  cmp "$work/ref/$f" "$work/cut/$f" || fail "after the interruption $f differs"
done

# A changed file, or another plan, runs the part again.
echo "# edited" >> "$work/ref/ensemble/summary.json"
"$popsim" run "$scenario" "${small[@]}" --out "$work/ref" > "$work/edited.out" || true
grep -q "^run: ensemble is done" "$work/edited.out" && fail "an edited ensemble was skipped"
grep -q "^run: meanfield is done" "$work/edited.out" || fail "the mean field ran again"
"$popsim" run "$scenario" "${small[@]}" --seed 5 --out "$work/ref" > "$work/seed.out" || true
grep -q "^run: ensemble is done" "$work/seed.out" && fail "another --seed skipped the ensemble"
grep -q "^run: meanfield is done" "$work/seed.out" || fail "--seed reran the mean field, which takes no seed"
echo "run stages: ok"
