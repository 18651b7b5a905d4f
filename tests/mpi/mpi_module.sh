#!/usr/bin/env bash
# MPI builds: OpenMPI is loaded only under a launcher. A plain start of the program (`--version`,
# `check`) loads none of OpenMPI's libraries (they sit in the module popsim_mpi.so, opened with
# dlopen under mpirun or srun), and a start under a launcher whose module cannot be opened fails
# at once with exit status 3 and a message naming the path tried, instead of running one rank
# as if alone. Registered by the root CMakeLists.txt only when POPSIM_MPI=ON.
# Usage: mpi_module.sh <popsim-binary> <repo-root> [mpirun]
set -euo pipefail
# shellcheck source=tests/mpi/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"

for command in --version "check $scenario --quiet"; do
  # shellcheck disable=SC2086 # the command's words
  LD_DEBUG=libs "$popsim" $command > "$work/out" 2> "$work/loader" ||
    fail "popsim $command failed: $(cat "$work/out")"
  grep -q "calling init: .*libstdc++" "$work/loader" || fail "LD_DEBUG=libs printed no libraries"
  ! grep -q "libmpi\|libopen-pal\|popsim_mpi" "$work/loader" ||
    fail "popsim $command loaded OpenMPI: $(grep -m1 "libmpi\|libopen-pal\|popsim_mpi" "$work/loader")"
done

missing="$work/no-such-folder/popsim_mpi.so"
status=0
OMPI_COMM_WORLD_SIZE=1 POPSIM_MPI_MODULE=$missing "$popsim" check "$scenario" > "$work/out" \
  2> "$work/err" || status=$?
[ "$status" -eq 3 ] || fail "a missing MPI module under a launcher exited $status, not 3"
grep -q "^popsim: error: started by an MPI launcher, but popsim's MPI module cannot be loaded (" \
  "$work/err" || fail "no message for the missing module: $(cat "$work/err")"
grep -qF "$missing" "$work/err" || fail "the message does not name $missing: $(cat "$work/err")"
[ -s "$work/out" ] && fail "a start without its MPI module printed: $(cat "$work/out")"

# Under mpirun the module is found beside the program and both ranks take part.
"${launch[@]}" "$popsim" ensemble "$scenario" --set agents.N=1000 --set time.horizon=2 \
  --replicates 4 --threads 1 --out "$work/ens" > "$work/mpi.out"
grep -q "^ensemble: 4 replicates on 1 thread x 2 ranks" "$work/mpi.out" ||
  fail "mpirun: $(cat "$work/mpi.out")"
echo "mpi module: ok"
