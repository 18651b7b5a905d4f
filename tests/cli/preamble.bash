# What the command-line tests share, sourced after `set -euo pipefail` with the test's arguments:
# the popsim binary ($1) and the repository root ($2), a work folder that is removed on exit
# together with every background process recorded in `pids`, the paper's fig1 scenario, and
# fail(), which ends the test with a message. (Not a test itself: tests/cli/*.sh are the tests.)
popsim=$(realpath "$1")
root=$(realpath "$2")
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
scenario="$root/tools/scenarios/paper/fig1.toml"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
