#!/usr/bin/env bash
# What a new user types wrong gets popsim's own message and exit status 2, with nothing written:
# an empty --out (which would write into the current folder), a folder given as the scenario,
# a negative --seed (named as --seed, not as the key it sets), and CLI11's own errors (with
# popsim's prefix and the command's usage line). Numbers take the forms scenario files take:
# --N 1e3,1e4 works because agents.N = 1e6 does.
# Usage: messages.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
small=(--set agents.N=200 --set time.horizon=2 --set time.output_step=0.5)

# expect_refusal TEXT COMMAND...: exit 2, TEXT on stderr, nothing written in the current folder.
expect_refusal() {
  local text=$1
  shift
  local here="$work/cwd" status=0
  rm -rf "$here" && mkdir "$here"
  (cd "$here" && "$popsim" "$@" > "$work/out" 2> "$work/err") || status=$?
  [ "$status" -eq 2 ] || fail "$* exited $status, expected 2: $(cat "$work/err")"
  grep -qF -- "$text" "$work/err" || fail "$*: stderr lacks '$text': $(cat "$work/err")"
  grep -q '^popsim: error: ' "$work/err" || fail "$*: no popsim prefix: $(cat "$work/err")"
  [ -z "$(ls -A "$here")" ] || fail "$* wrote $(ls -A "$here")"
}

for command in meanfield simulate ensemble validate run; do
  expect_refusal "an empty output folder" "$command" "$scenario" "${small[@]}" --out ""
done
expect_refusal "an empty output folder" tune-bench "$root/tools/scenarios/tuning/tiny_bench.toml" \
  --out ""
expect_refusal "is a directory, not a scenario file" check "$root/tools/scenarios/paper"
expect_refusal "is a directory, not a bench file" tune-bench "$root/tools/scenarios/tuning"
expect_refusal "key '--seed': expected a whole number >= 0" simulate "$scenario" --seed -1
expect_refusal "key '--threads': expected a whole number in 1..1024" \
  ensemble "$scenario" "${small[@]}" --threads 2.5
expect_refusal "key '--N': expected a whole number in 1..1000000000000" \
  validate "$scenario" --N 1000,ten
# CLI11's errors: popsim's prefix, then the usage line of the command.
expect_refusal "Usage: popsim check [OPTIONS] SCENARIO" check "$scenario" --sett x
expect_refusal "The following argument was not expected: --bogus" \
  meanfield "$scenario" --bogus

# The number forms of scenario files, on the command line.
"$popsim" validate "$scenario" "${small[@]}" --N 1e2,1_000 --replicates 2e0 --seed 7.0 \
  --threads 1 --out "$work/v" --quiet || [ $? -ne 2 ] || fail "--N 1e2,1_000 was refused"
python3 - "$work/v/summary.json" <<'PY' || fail "validate did not read the number forms"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["N"] == [100, 1000] and s["replicates"] == 2 and s["seed"] == 7, s
PY
echo "messages: ok"
