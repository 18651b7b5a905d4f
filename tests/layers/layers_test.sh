#!/usr/bin/env bash
# The layer order (tools/check_layers.py) holds in the source tree, and the check fails, naming
# the file, line and edge, on a tree with deliberate back-edges (tests/layers/back_edge/).
#   usage: layers_test.sh ROOT
set -u
root=$1
check=$root/tools/check_layers.py
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

out=$(/usr/bin/python3 "$check" "$root" 2>&1) || fail "the source tree breaks the layer order: $out"

out=$(/usr/bin/python3 "$check" "$root/tests/layers/back_edge" 2>&1)
status=$?
[ "$status" -eq 1 ] || fail "back_edge: exit $status, expected 1"
expect() {
  grep -qF -- "$1" <<<"$out" || fail "back_edge: output lacks '$1'"
}
expect "back_edge/include/popsim/model/problem.hpp:3: model includes popsim/scenario/scenario.hpp from the layer above it 'scenario'"
expect "back_edge/src/popsim/meanfield/solver.cpp:2: meanfield includes popsim/agents/detail/engine.hpp from the layer above it 'agents'"
expect "back_edge/src/popsim/scenario/reader.cpp:2: scenario includes popsim/agents/detail/engine.hpp, an internal header of 'agents'"
expect "back_edge/src/python/module.cpp:2: python includes popsim/agents/detail/engine.hpp, an internal header of 'agents'"
expect "4 include(s) against the layer order"
# The allowed edges (scenario -> model, python -> io) are not reported.
grep -q "include/popsim/scenario/scenario.hpp" <<<"$out" && fail "back_edge: an allowed edge was reported"
grep -q "popsim/io/summary.hpp" <<<"$out" && fail "back_edge: python -> io was reported"

[ "$failures" -eq 0 ] && echo "layers_test: all checks passed"
[ "$failures" -eq 0 ]
