#!/usr/bin/env bash
# `cmake --install` into a fresh prefix, then the installed program run from another folder: it
# finds its plotting scripts next to itself and writes the figures; a program built against
# the installed headers and libraries (find_package(popsim CONFIG)) runs; and, in a build with
# the Python module, the installed package imports from its site-packages folder and runs; in
# a build with MPI, the installed program runs under mpirun with the installed MPI module.
#   usage: install_test.sh BUILD_DIR ROOT
set -u
build=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" 2>&1 ||
  { cat "$work/install.log"; fail "cmake --install failed"; exit 1; }
for file in bin/popsim share/popsim/tools/plot.py share/popsim/python/popsim_plot/cli.py \
  include/popsim/model/problem.hpp lib/cmake/popsim/popsimConfig.cmake; do
  [ -e "$work/prefix/$file" ] || fail "not installed: $file"
done

mkdir "$work/elsewhere"
(cd "$work/elsewhere" && "$work/prefix/bin/popsim" run "$root/tools/scenarios/paper/fig2.toml" \
  --out fig2 --set time.horizon=5 --quiet) >"$work/run.log" 2>&1 ||
  { cat "$work/run.log"; fail "the installed popsim run failed"; }
for figure in trajectory simplex; do
  [ -s "$work/elsewhere/fig2/figures/$figure.png" ] || fail "no $figure.png from the installed popsim"
done

# A build with MPI installs its MPI module, and the installed program opens it under mpirun.
mpirun=$(sed -n 's/^MPIEXEC_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
if grep -q '^POPSIM_MPI:BOOL=ON$' "$build/CMakeCache.txt"; then
  module=$(find "$work/prefix" -name popsim_mpi.so)
  [ -n "$module" ] || fail "not installed: popsim_mpi.so"
  launch=("$mpirun" --oversubscribe -np 2)  # loopback, as tests/mpi/preamble.bash
  [ "$(id -u)" -eq 0 ] && launch+=(--allow-run-as-root)
  (cd "$work/elsewhere" && OMPI_MCA_btl=self,vader,tcp OMPI_MCA_btl_tcp_if_include=lo \
    OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_btl_vader_single_copy_mechanism=none \
    "${launch[@]}" "$work/prefix/bin/popsim" ensemble "$root/tools/scenarios/paper/fig2.toml" \
    --set agents.N=500 --set time.horizon=1 --replicates 2 --threads 1 --out mpi) \
    >"$work/mpi.log" 2>&1 || { cat "$work/mpi.log"; fail "the installed popsim under mpirun failed"; }
  grep -q "^ensemble: 2 replicates on 1 thread x 2 ranks, " "$work/mpi.log" ||
    fail "the installed popsim under mpirun: $(cat "$work/mpi.log")"
fi

cmake -S "$root/tests/install" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/consumer.log" 2>&1 &&
  cmake --build "$work/consumer" >>"$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log"; fail "a program could not be built against the installed popsim"; }
shares=$("$work/consumer/consumer") || fail "the consumer program failed"
[ "$(wc -w <<<"$shares")" -eq 3 ] || fail "the consumer printed '$shares'"

site=$(sed -n 's/^POPSIM_PYTHON_INSTALL_DIR:[A-Z]*=//p' "$build/CMakeCache.txt")
python=$(sed -n 's/^PYTHON_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
if [ -n "$site" ]; then
  (cd "$work/elsewhere" && PYTHONPATH="$work/prefix/$site" "$python" -c "
import popsim, popsim.plot
assert popsim.__file__.startswith('$work/prefix/'), popsim.__file__
r = popsim.meanfield(popsim.Scenario.from_file('$root/tools/scenarios/paper/fig2.toml'))
popsim.plot.save(popsim.plot.trajectory(r), 'from_python.png')
") >"$work/python.log" 2>&1 || { cat "$work/python.log"; fail "the installed Python module failed"; }
  [ -s "$work/elsewhere/from_python.png" ] || fail "no figure from the installed Python module"
fi

[ "$failures" -eq 0 ] && echo "install_test: all checks passed"
[ "$failures" -eq 0 ]
