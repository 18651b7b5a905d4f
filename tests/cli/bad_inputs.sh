#!/usr/bin/env bash
# Runs every case in tests/bad_inputs/: each file states in its first lines the arguments
# (`{}` is the file itself), the expected exit status and a fragment of the expected message.
# A case passes when popsim exits with that status, prints the fragment on stderr, does not
# crash, and writes nothing.
set -u
popsim=$(realpath "$1")
root=$(realpath "$2")
failures=0
count=0
for case_file in "$root"/tests/bad_inputs/*.toml; do
  count=$((count + 1))
  args=$(sed -n 's/^# args: //p' "$case_file")
  want_exit=$(sed -n 's/^# exit: //p' "$case_file")
  want_text=$(sed -n 's/^# expect: //p' "$case_file")
  work=$(mktemp -d)
  # shellcheck disable=SC2086
  (cd "$work" && timeout 30 "$popsim" ${args//\{\}/$case_file} >"$work.out" 2>"$work.err")
  got_exit=$?
  problem=""
  [ "$got_exit" = "$want_exit" ] || problem="exit $got_exit, expected $want_exit"
  grep -qF -- "$want_text" "$work.err" || problem="$problem; stderr lacks '$want_text'"
  grep -qiE 'internal error|terminate called|Segmentation|Aborted' "$work.err" && problem="$problem; crashed"
  [ -z "$(ls -A "$work")" ] || problem="$problem; wrote files: $(ls -A "$work" | tr '\n' ' ')"
  if [ -n "$problem" ]; then
    failures=$((failures + 1))
    echo "FAIL $(basename "$case_file"): $problem"
    sed 's/^/    stderr: /' "$work.err"
  fi
  rm -rf "$work" "$work.out" "$work.err"
done
echo "$((count - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
