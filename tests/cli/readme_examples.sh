#!/usr/bin/env bash
# The README's examples run as written: every line of its examples block that starts with
# build/popsim is run from a scratch folder laid out like the repository (tools/ linked in),
# with build/popsim being the binary under test. Each must exit 0 and write what it says.
set -euo pipefail
popsim=$(realpath "$1")
root=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/build"
ln -s "$root/tools" "$work/tools"
ln -s "$popsim" "$work/build/popsim"
examples=$(awk '/^Examples/{found=1} found && /^```sh/{inside=1; next} inside && /^```/{exit} inside' "$root/README.md" | grep '^build/popsim')
[ -n "$examples" ] || { echo "no examples found in README.md"; exit 1; }
count=0
cd "$work"
while IFS= read -r line; do
  count=$((count + 1))
  echo "+ $line"
  bash -c "$line --quiet" >/dev/null || { echo "FAILED: $line"; exit 1; }
done <<< "$examples"
for f in out/fig2-mf/trajectory.csv out/fig1/meanfield/sweep.csv out/fig1/simulate/trajectory.csv out/fig1/ensemble/sweep.csv \
         out/fig1/validate/validation.csv out/fig3/meanfield/trajectory.csv out/fig3/figures/trajectory.png; do
  [ -s "$f" ] || { echo "missing output: $f"; exit 1; }
done
echo "$count passed, 0 failed"
