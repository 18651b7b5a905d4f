#!/usr/bin/env bash
# MPI: `mpirun -np 2 popsim run` gives the bytes of one process; rank 0 alone runs the serial
# parts (mean field, replicate 0) and writes, so each part reports once; the ranks share the
# ensemble and the validation; run again under mpirun, every part is reported done, once.
# Registered by the root CMakeLists.txt only when POPSIM_MPI=ON.
# Usage: mpi_run.sh <popsim-binary> <repo-root> [mpirun]
set -euo pipefail
# shellcheck source=tests/mpi/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"

small=(--set agents.N=3000 --set time.horizon=10 --set time.output_step=0.5 --seed 8
       --set ensemble.replicates=6 --set validate.N=[1000,4000] --set validate.replicates=6
       --no-figures)
one=0; "$popsim" run "$scenario" "${small[@]}" --out "$work/one" --threads 2 > "$work/one.out" ||
  one=$?
mpi=0; "${launch[@]}" "$popsim" run "$scenario" "${small[@]}" --out "$work/mpi" --threads 1 \
  > "$work/mpi.out" 2> "$work/mpi.err" || mpi=$?
[ "$mpi" -eq "$one" ] || fail "2 ranks exited $mpi, one process $one: $(cat "$work/mpi.err")"
for f in meanfield/trajectory.csv ensemble/ensemble.csv ensemble/replicate0/trajectory.csv \
         validate/validation.csv; do
  cmp "$work/one/$f" "$work/mpi/$f" || fail "2 ranks: $f differs from one process"
done
for line in "^popsim meanfield: " "^ensemble: 6 replicates on 1 thread x 2 ranks" "^simulate: " \
            "^validate: " "^run: wrote "; do
  [ "$(grep -c "$line" "$work/mpi.out")" -eq 1 ] ||
    fail "'$line' printed $(grep -c "$line" "$work/mpi.out") times: $(cat "$work/mpi.out")"
done
[ -e "$work/mpi/ensemble/.checkpoint" ] && fail "checkpoint left after the MPI run"

again=0; "${launch[@]}" "$popsim" run "$scenario" "${small[@]}" --out "$work/mpi" --threads 1 \
  > "$work/again.out" || again=$?
[ "$again" -eq "$one" ] || fail "the second MPI run exited $again"
for part in meanfield ensemble replicate0 validate; do
  [ "$(grep -c "^run: $part is done" "$work/again.out")" -eq 1 ] ||
    fail "$part not reported done once: $(cat "$work/again.out")"
done
echo "mpi run: ok"
