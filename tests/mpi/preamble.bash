# What the MPI tests share, sourced after `set -euo pipefail` with the test's arguments (the
# popsim binary, the repository root and mpirun): the command-line tests' preamble, and
# `launch`, the mpirun command line for 2 ranks on one machine over loopback, with no
# cross-process memory attach (often not permitted in containers). (Not a test itself.)
# shellcheck source=tests/cli/preamble.bash
source "$(dirname "${BASH_SOURCE[0]}")/../cli/preamble.bash" "$@"
mpirun=${3:-mpirun}
launch=("$mpirun" --oversubscribe -np 2)
[ "$(id -u)" -eq 0 ] && launch+=(--allow-run-as-root)  # CI runs as root
export OMPI_MCA_btl=self,vader,tcp OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo
export OMPI_MCA_btl_vader_single_copy_mechanism=none
