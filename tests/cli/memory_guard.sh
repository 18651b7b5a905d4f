#!/usr/bin/env bash
# The memory guard: an exact run whose estimated memory exceeds what the machine has available
# is refused before it starts (exit 2, the estimate, agents.method = "tau-leap" and --force
# named, nothing written), whatever the command; --force runs it; tau-leap's memory does not
# grow with N. POPSIM_MEMORY_LIMIT plays a small machine so that the runs stay small.
# Usage: memory_guard.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
short=(--set time.horizon=2 --set time.output_step=0.5)

# refused TEXT COMMAND...: exit 2 with TEXT and the remedies on stderr, no output folder.
refused() {
  local text=$1 status=0
  shift
  "$@" --out "$work/refused" > /dev/null 2> "$work/err" || status=$?
  [ "$status" -eq 2 ] || fail "$* exited $status, expected 2: $(cat "$work/err")"
  for part in "$text" "would need an estimated" 'agents.method = "tau-leap"' "--force"; do
    grep -qF -- "$part" "$work/err" || fail "$*: stderr lacks '$part': $(cat "$work/err")"
  done
  [ -e "$work/refused" ] && fail "$* wrote output"
  return 0
}

# 10^12 exact agents: up to 8 TB of arrival times, more than any test machine has.
refused "key '--set agents.N': this simulation" "$popsim" simulate "$scenario" \
  --set agents.N=1e12 "${short[@]}"
# A machine with 2 MB: 10^6 agents (up to 10.1 MB in transit: three strategies of one population
# keep FIFOs per pair, 8 bytes each, a quarter spare) do not fit, for every command.
export POPSIM_MEMORY_LIMIT=2e6
refused "this simulation would need an estimated 10.1 MB" "$popsim" simulate "$scenario" \
  --set agents.N=1e6 "${short[@]}"
refused "this ensemble" "$popsim" ensemble "$scenario" --set agents.N=1e6 "${short[@]}" \
  --replicates 4 --threads 1
refused "key '--N': this validation" "$popsim" validate "$scenario" "${short[@]}" \
  --N 1000,1000000 --replicates 2 --threads 1
refused "this ensemble" "$popsim" run "$scenario" --set agents.N=1e6 "${short[@]}" \
  --set ensemble.replicates=2 --no-figures
# The stored replicates alone: 10^4 replicates x 10^3 rows x 6 doubles = 480 MB.
status=0
"$popsim" ensemble "$scenario" --set agents.N=10 --set time.horizon=100 \
  --replicates 10000 --threads 1 --out "$work/store" 2> "$work/err" || status=$?
[ "$status" -eq 2 ] && grep -q "fewer replicates or a larger time.output_step" "$work/err" ||
  fail "a store that does not fit: exit $status, $(cat "$work/err")"

# --force runs it anyway; tau-leap needs no transit store.
"$popsim" simulate "$scenario" --set agents.N=1e6 "${short[@]}" --force --out "$work/forced" \
  --quiet || fail "--force did not run the simulation"
[ -s "$work/forced/trajectory.csv" ] || fail "--force wrote no trajectory"
"$popsim" simulate "$scenario" --set agents.N=1e12 --set agents.method=tau-leap "${short[@]}" \
  --out "$work/leap" --quiet || fail "tau-leap with 10^12 agents was refused"
echo "memory guard: ok"
