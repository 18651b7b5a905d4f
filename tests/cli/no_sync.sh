#!/usr/bin/env bash
# --no-sync (outputs renamed into place without an fsync first) writes the same bytes as the
# default, issues no fsync (checked with strace when it is installed), and is accepted after
# the command name like the other global options.
# Usage: no_sync.sh <popsim-binary> <repo-root>
set -euo pipefail
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"
short=(--set time.horizon=5 --set agents.N=2000 --quiet)

"$popsim" meanfield "$scenario" "${short[@]}" --out "$work/synced/mf" || fail "meanfield exited $?"
"$popsim" --no-sync meanfield "$scenario" "${short[@]}" --out "$work/unsynced/mf" \
  || fail "meanfield --no-sync exited $?"
"$popsim" simulate "$scenario" "${short[@]}" --out "$work/synced/sim" || fail "simulate exited $?"
"$popsim" simulate "$scenario" --no-sync "${short[@]}" --out "$work/unsynced/sim" \
  || fail "simulate --no-sync exited $?"
diff -r -x summary.json "$work/synced" "$work/unsynced" || fail "--no-sync changed the outputs"

if command -v strace >/dev/null; then
  synced=$(strace -f -e trace=fsync "$popsim" meanfield "$scenario" "${short[@]}" \
             --out "$work/s2" 2>&1 >/dev/null | grep -c '^fsync\|] fsync' || true)
  unsynced=$(strace -f -e trace=fsync "$popsim" meanfield "$scenario" "${short[@]}" --no-sync \
               --out "$work/u2" 2>&1 >/dev/null | grep -c '^fsync\|] fsync' || true)
  [ "$synced" -ge 2 ] || fail "the default wrote $synced fsyncs (one per file expected)"
  [ "$unsynced" -eq 0 ] || fail "--no-sync still wrote $unsynced fsyncs"
else
  echo "no_sync: strace is not installed, so the fsync count was not checked"
fi
echo "no_sync: ok"
