#!/usr/bin/env bash
# MPI: `mpirun -np 2` on loopback gives the same bytes as one process, for an
# ensemble with a sweep and for a validation; a rank killed mid-way stops the job with a
# message, and --resume continues from rank 0's checkpoint to the same bytes.
# Registered by the root CMakeLists.txt only when POPSIM_MPI=ON.
# Usage: mpi_ensemble.sh <popsim-binary> <repo-root> [mpirun]
set -euo pipefail
# shellcheck source=tests/mpi/preamble.bash
source "$(dirname "$0")/preamble.bash" "$@"

ens=(--set agents.N=3000 --set time.horizon=10 --set time.output_step=0.5 --seed 8 --quiet)
sweep=(--sweep rate.lambda=0.5,1 --replicates 9)
"$popsim" ensemble "$scenario" "${ens[@]}" "${sweep[@]}" --out "$work/one" --threads 2
"${launch[@]}" "$popsim" ensemble "$scenario" "${ens[@]}" "${sweep[@]}" --out "$work/mpi" --threads 1
for f in sweep.csv rate.lambda=0.5/ensemble.csv rate.lambda=1/ensemble.csv; do
  cmp "$work/one/$f" "$work/mpi/$f" || fail "2 ranks: $f differs from one process"
done
[ -e "$work/mpi/.checkpoint" ] && fail "checkpoint left after the MPI run"

val=(--set time.horizon=10 --set time.output_step=0.5 --N 1000,4000 --replicates 8 --seed 9 --quiet)
one_status=0; "$popsim" validate "$scenario" "${val[@]}" --out "$work/vone" || one_status=$?
mpi_status=0; "${launch[@]}" "$popsim" validate "$scenario" "${val[@]}" --out "$work/vmpi" || mpi_status=$?
[ "$one_status" -eq "$mpi_status" ] || fail "validate exit $mpi_status on 2 ranks, $one_status on one"
cmp "$work/vone/validation.csv" "$work/vmpi/validation.csv" || fail "2 ranks: validation.csv differs"

# A rank that dies: SIGKILL rank 1 once rank 0's checkpoint holds records; mpirun then stops the
# job. What popsim must do: write no ensemble.csv, keep in its checkpoint every replicate rank 0
# had received (whole records, 48 bytes of header and counts plus 41 rows of t, 3 x, 3 y and
# lambda each), and on --resume load exactly those and run only the others, to the same bytes.
big=(--set agents.N=200000 --set time.horizon=20 --set time.output_step=0.5 --seed 5 --replicates 16)
record=$((48 + 41 * 8 * 8))
"$popsim" ensemble "$scenario" "${big[@]}" --out "$work/ref" --threads 2 --quiet
"${launch[@]}" "$popsim" ensemble "$scenario" "${big[@]}" --out "$work/dead" --threads 1 --quiet \
  > "$work/dead.out" 2> "$work/dead.err" &
job=$!; pids+=("$job")
log="$work/dead/.checkpoint/replicates.log"
for _ in $(seq 400); do [ -s "$log" ] && break; sleep 0.05; done
[ -s "$log" ] || fail "no checkpoint records after 20 s"
rank1=""
for p in $(pgrep -P "$job"); do
  grep -qz '^OMPI_COMM_WORLD_RANK=1$' "/proc/$p/environ" 2>/dev/null && rank1=$p
done
[ -n "$rank1" ] || fail "rank 1 not found among the children of mpirun"
kill -9 "$rank1"
status=0; wait "$job" || status=$?
[ "$status" -ne 0 ] || fail "the job succeeded although rank 1 was killed"
[ -e "$work/dead/ensemble.csv" ] && fail "a job with a dead rank wrote ensemble.csv"
kept=$(($(stat -c %s "$log") / record))
[ "$kept" -ge 1 ] && [ "$kept" -lt 16 ] || fail "$kept whole records in the checkpoint"
"${launch[@]}" "$popsim" ensemble "$scenario" "${big[@]}" --out "$work/dead" --threads 1 --resume \
  > "$work/resume.out" 2> "$work/resume.err"
grep -q "^ensemble: resuming from .*/dead/.checkpoint ($kept finished replicates" "$work/resume.err" ||
  fail "the resume did not load the $kept records rank 0 had: $(cat "$work/resume.err")"
grep -q "^ensemble: 16 replicates on 1 thread x 2 ranks" "$work/resume.out" ||
  fail "resume: $(cat "$work/resume.out")"
cmp "$work/ref/ensemble.csv" "$work/dead/ensemble.csv" || fail "resumed MPI run differs"
echo "mpi ensemble: ok"
