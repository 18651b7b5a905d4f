#!/usr/bin/env bash
# Fuzzes the scenario loader for a bounded time without touching the repository: new inputs go
# to a temporary directory, the seed directories are only read, and a crashing input is saved
# in FINDINGS (with the fuzzer's report on stderr) to be turned into a regression case.
#   run_fuzz.sh FUZZER DICT SECONDS FINDINGS SEED_DIR...
# POPSIM_FUZZ_SEED fixes libFuzzer's random seed (to reproduce a run); default: a fresh one.
set -euo pipefail
fuzzer=$1 dict=$2 seconds=$3 findings=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$findings"
# -timeout: an input that runs 20 s is a hang (the slowest inputs take about 2 s);
# -max_len: room for the largest seeds and more.
status=0
"$fuzzer" -dict="$dict" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
  -max_len=8192 -seed="${POPSIM_FUZZ_SEED:-0}" -artifact_prefix="$findings/" \
  -print_final_stats=1 "$work" "$@" || status=$?
if [ "$status" -ne 0 ]; then
  echo "run_fuzz.sh: the fuzzer found a problem (exit $status); the input is in $findings:" >&2
  ls -l "$findings" >&2
  echo "add it to tests/fuzz/regressions/ once it is fixed" >&2
fi
exit "$status"
