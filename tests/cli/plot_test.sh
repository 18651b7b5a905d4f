#!/usr/bin/env bash
# tools/plot.py on the synthetic popsim output folders in tests/data/plot/ (see make_fixtures.py
# there): the figures each folder allows, the formats, --help, and clear errors without a
# traceback for missing or malformed input; the scripts found through a link and in an installed
# tree; `plot.py sweep` on real sweeps that the binary writes (an ensemble over two keys, a mean
# field over three); tools/plot_tune_bench.py; the unit tests of python/popsim_plot.
# Usage: bash plot_test.sh <popsim-binary> <repo-root>
set -uo pipefail
popsim=${1:?usage: plot_test.sh <popsim-binary> <repo-root>}
root=${2:?usage: plot_test.sh <popsim-binary> <repo-root>}
plot=$root/tools/plot.py
data=$root/tests/data/plot
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# Runs plot.py, keeping its exit status in $status, stdout in $work/out, stderr in $work/err.
run_plot() {
  "$plot" "$@" >"$work/out" 2>"$work/err"
  status=$?
  if grep -q Traceback "$work/err"; then
    fail "plot.py $*: traceback on stderr"
    cat "$work/err" >&2
  fi
}

expect_ok() {
  run_plot "$@"
  [ "$status" -eq 0 ] || { fail "plot.py $*: exit $status, expected 0"; cat "$work/err" >&2; }
}

# expect_error PATTERN ARGS...: exit 2 and a 'plot.py: error: ...PATTERN' line on stderr.
expect_error() {
  local pattern=$1
  shift
  run_plot "$@"
  [ "$status" -eq 2 ] || fail "plot.py $*: exit $status, expected 2"
  grep -q "^plot.py: error: .*$pattern" "$work/err" ||
    { fail "plot.py $*: stderr lacks 'plot.py: error: ...$pattern'"; cat "$work/err" >&2; }
}

# A PNG of a column-wide figure: the signature, more than 10 kB, 3.4 in at 300 dpi = 1020 px.
check_png() {
  local file=$1 width=${2:-1020}
  [ -f "$file" ] || { fail "$file: not written"; return; }
  [ "$(head -c 4 "$file" | tail -c 3)" = PNG ] || fail "$file: not a PNG"
  local size
  size=$(wc -c <"$file")
  [ "$size" -gt 10240 ] || fail "$file: only $size bytes"
  local w
  w=$(od -An -tu1 -j16 -N4 "$file" | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4}')
  [ "$w" -eq "$width" ] || fail "$file: $w px wide, expected $width"
}

/usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null ||
  { echo "FAIL: /usr/bin/python3 lacks matplotlib or numpy; run tools/setup" >&2; exit 1; }
[ -x "$plot" ] || fail "$plot is not executable"

# --help documents the use.
expect_ok --help
grep -q "^usage: plot.py" "$work/out" || fail "--help: no usage line"
cp "$work/out" "$work/help"
for figure in run trajectory lambda simplex validation sweep; do
  grep -q "^ *$figure " "$work/help" || fail "--help does not list '$figure'"
  expect_ok "$figure" --help
  grep -q "^usage: plot.py $figure" "$work/out" || fail "$figure --help: no usage line"
done

# A fixed-rate run folder: trajectory, simplex and validation; no lambda figure (rate is fixed).
expect_ok run "$data/fig1" --out "$work/fig1"
for figure in trajectory simplex validation; do check_png "$work/fig1/$figure.png"; done
[ ! -e "$work/fig1/lambda.png" ] || fail "fig1: lambda.png written for a fixed rate"
grep -q "skipped lambda" "$work/out" || fail "fig1: no note that lambda was skipped"
[ ! -e "$data/fig1/figures" ] || fail "run --out wrote into the fixture folder"

# A tuned run folder (Algorithm 1): the lambda figure too.
expect_ok run "$data/tuned" --out "$work/tuned" --quiet
for figure in trajectory lambda simplex; do check_png "$work/tuned/$figure.png"; done
[ ! -s "$work/out" ] || fail "--quiet printed: $(cat "$work/out")"

# One command's folder, the default figure folder DIR/figures, and SVG / PDF.
cp -r "$data/fig1/validate" "$work/validate"
expect_ok run "$work/validate" --format svg
grep -q "<svg" "$work/validate/figures/validation.svg" || fail "run --format svg: no SVG written"
expect_ok trajectory "$data/fig1/meanfield" --ensemble "$data/fig1/ensemble" --out "$work/t.svg"
grep -q "<svg" "$work/t.svg" || fail "trajectory --out t.svg: not an SVG"
expect_ok simplex "$data/fig1/meanfield/trajectory.csv" \
  --replicate "$data/fig1/ensemble/replicate0" --format pdf --out "$work/simplex"
[ "$(head -c 5 "$work/simplex.pdf")" = "%PDF-" ] || fail "simplex --format pdf: not a PDF"

# The single figures, restyled.
expect_ok trajectory "$data/fig1/meanfield" --layout side --out "$work/side.png"
check_png "$work/side.png" 2100
expect_ok lambda "$data/tuned/meanfield" --ensemble "$data/tuned/ensemble" --width 5 \
  --time-axis linear --title "Algorithm 1" --out "$work/lambda.png"
check_png "$work/lambda.png" 1500
expect_ok validation "$data/fig1/validate/validation.csv" --out "$work/validation.png"
check_png "$work/validation.png"

# A folder lacking a file, wrong input and wrong usage: exit 2, a clear message, no traceback.
expect_error "incomplete/meanfield/trajectory.csv: file not found" run "$data/incomplete"
expect_error "no such folder" run "$work/nowhere"
expect_error "no popsim output here" run "$data"
expect_error "validation.csv: file not found" validation "$data/fig1/meanfield"
expect_error "unexpected header 't,quantity,.*ensemble.csv" \
  trajectory "$data/fig1/ensemble/ensemble.csv"
mkdir -p "$work/bad"
printf 't,x1,x2,y1,y2,y,lambda,storage,dist_ne\n0,0.5,0.5,0,0,0,1,,\n1,0.5,oops,0,0,0,1,,\n' \
  >"$work/bad/trajectory.csv"
expect_error "line 3, column 'x2': 'oops' is not a number" trajectory "$work/bad"
printf 't,x1,x2,y1,y2,y,lambda\n0,0.5,0.5,0,0,0,1\n1,0.5\n' >"$work/bad/trajectory.csv"
expect_error "line 3: 2 fields, the header has 7" trajectory "$work/bad"
printf 't,x1,x2,y1,y2,y,lambda\n0,0.5,0.5,0,0,0,1\n1,0.5,0.5,0,0,0,1\n' >"$work/bad/trajectory.csv"
expect_error "simplex plot needs 3" simplex "$work/bad/trajectory.csv" --out "$work/bad/s.png"
echo '{"command": "meanfield", "lambda_updates": 3' >"$work/bad/summary.json"
expect_error "summary.json: not valid JSON" lambda "$work/bad"
echo '{"command": "meanfield", "lambda_updates": [[0, "fast"]]}' >"$work/bad/summary.json"
expect_error "'lambda_updates' must be a non-empty list of \[t, lambda\]" lambda "$work/bad"
expect_error "unknown figure format '.jpg'" validation "$data/fig1/validate" --out "$work/v.jpg"
run_plot trajectory
[ "$status" -eq 2 ] || fail "trajectory without input: exit $status, expected 2"
run_plot run "$data/fig1" --format gif
[ "$status" -eq 2 ] || fail "--format gif: exit $status, expected 2"
[ ! -e "$work/bad/s.png" ] || fail "a figure was written despite the error"

# The package is found from the script's real location: through a link to the script, and in an
# installed tree (PREFIX/share/popsim/tools/plot.py beside PREFIX/share/popsim/python/).
mkdir -p "$work/bin" "$work/prefix/share/popsim/tools"
ln -s "$plot" "$work/bin/plot.py"
plot=$work/bin/plot.py expect_ok validation "$data/fig1/validate" --out "$work/linked.png"
check_png "$work/linked.png"
cp "$plot" "$root/tools/plot_tune_bench.py" "$work/prefix/share/popsim/tools/"
cp -r "$root/python" "$work/prefix/share/popsim/python"
plot=$work/prefix/share/popsim/tools/plot.py expect_ok run "$data/tuned" --out "$work/installed" -q
for figure in trajectory lambda simplex; do check_png "$work/installed/$figure.png"; done

# plot.py sweep on real sweeps: an ensemble over two keys (lines per value of the second, a
# heat map, the 95% intervals) and a mean field over three (--where fixes the third).
scenario=$root/tools/scenarios/paper/fig1.toml
small=(--set agents.N=300 --set time.horizon=10 --set time.output_step=0.5 --quiet)
"$popsim" ensemble "$scenario" "${small[@]}" --replicates 4 --threads 2 --out "$work/esweep" \
  --sweep rate.lambda=0.1,0.3,1 --sweep protocol.rho=0.1,0.25 ||
  fail "popsim ensemble --sweep failed"
expect_ok sweep "$work/esweep"
for metric in transit_average t_reach tail_amplitude; do
  check_png "$work/esweep/figures/sweep_$metric.png"
  check_png "$work/esweep/figures/sweep_${metric}_map.png"
  grep -q "wrote $work/esweep/figures/sweep_${metric}_map.png" "$work/out" ||
    fail "sweep: the map of $metric is not listed"
done
[ ! -e "$work/esweep/figures/sweep_final_lambda.png" ] ||
  fail "sweep: final_lambda drawn although it is the swept rate.lambda"
"$popsim" meanfield "$scenario" --set time.horizon=10 --quiet --out "$work/msweep" \
  --sweep rate.lambda=0.1,1 --sweep protocol.rho=0.1,0.25 --sweep initial.x=[0.6,0.3,0.1],[0.2,0.3,0.5] ||
  fail "popsim meanfield --sweep failed"
expect_error "3 swept keys vary but a figure shows two: fix initial.x with --where" \
  sweep "$work/msweep"
expect_ok sweep "$work/msweep" --where initial.x=[0.2,0.3,0.5] --metric y_final --x protocol.rho \
  --lines rate.lambda --draw lines --format svg --out "$work/mfig"
grep -q "<svg" "$work/mfig/sweep_y_final.svg" || fail "sweep --format svg: no SVG"
[ "$(ls "$work/mfig")" = sweep_y_final.svg ] || fail "sweep --draw lines: $(ls "$work/mfig")"
expect_ok sweep "$work/msweep/sweep.csv" --where initial.x=[0.6,0.3,0.1] \
  --where protocol.rho=0.25 --metric tail_amplitude --out "$work/mone"
check_png "$work/mone/sweep_tail_amplitude.png"
grep -q "skipped the heat maps: only rate.lambda varies" "$work/out" ||
  fail "sweep over one free key: no note that the maps were skipped"
expect_error "no metric 'speed' (allowed: transit_average, t_reach" sweep "$work/esweep" \
  --metric speed
expect_error "--where 'agents.N=5': expected KEY=VALUE with KEY one of the swept keys" \
  sweep "$work/esweep" --where agents.N=5
expect_error "--where 'rate.lambda=2': rate.lambda has the values 0.1, 0.3, 1" \
  sweep "$work/esweep" --where rate.lambda=2
expect_error "a heat map needs two swept keys" sweep "$work/esweep" --where protocol.rho=0.1 \
  --draw map
expect_error "sweep.csv: file not found" sweep "$data/fig1"

# tools/plot_tune_bench.py: a figure from a small curves.csv; a clear error without one.
mkdir -p "$work/bench"
printf 'game,policy,mode,t,distance,transit,lambda\nrps,paper,meanfield,0,0.3,0,1\n' >"$work/bench/curves.csv"
printf 'rps,paper,meanfield,1,0.1,0,1\nrps,paper,agents,1,0.2,0,1\nrps,paper,agents,2,0.05,0,1\n' \
  >>"$work/bench/curves.csv"
"$work/prefix/share/popsim/tools/plot_tune_bench.py" "$work/bench" --quiet 2>"$work/err" ||
  { fail "plot_tune_bench.py: exit $?"; cat "$work/err" >&2; }
[ "$(head -c 4 "$work/bench/tune_bench.png" | tail -c 3)" = PNG ] ||
  fail "plot_tune_bench.py: no PNG written"
"$root/tools/plot_tune_bench.py" "$work/nowhere" 2>"$work/err"
status=$?
[ "$status" -eq 2 ] || fail "plot_tune_bench.py without curves.csv: exit $status, expected 2"
grep -q "^plot_tune_bench.py: .*curves.csv" "$work/err" && ! grep -q Traceback "$work/err" ||
  { fail "plot_tune_bench.py without curves.csv: unclear message"; cat "$work/err" >&2; }

# The package's unit tests: the figures draw any object with the documented attributes.
/usr/bin/python3 "$root/tests/python/test_popsim_plot.py" >"$work/out" 2>&1 ||
  { fail "tests/python/test_popsim_plot.py"; cat "$work/out" >&2; }

if [ "$failures" -gt 0 ]; then
  echo "plot_test: $failures failure(s)" >&2
  exit 1
fi
echo "plot_test: all checks passed"
