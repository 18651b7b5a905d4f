#!/usr/bin/env bash
# Acceptance of `popsim check` on the paper's game: contractive, B = sqrt(7) to 1e-9, the unique
# Nash equilibrium (1/3, 1/3, 1/3), largest admissible rho exactly 1/4, M = 46.31 to 0.01.
set -euo pipefail
popsim=$1
root=$2
"$popsim" check "$root/tools/scenarios/paper/fig1.toml" --json | /usr/bin/python3 -c '
import json, math, sys
r = json.load(sys.stdin)
assert r["n"] == 3, r["n"]
assert r["contractive"] is True
assert r["contractivity_eigenvalue"] < 0
assert abs(r["B"] - math.sqrt(7)) < 1e-9, r["B"]
ne = r["nash_equilibria"]
assert len(ne) == 1 and all(abs(v - 1 / 3) < 1e-12 for v in ne[0]), ne
assert r["rho_max"] == 0.25, r["rho_max"]
assert r["rho_admissible"] is True
assert abs(r["algorithm1"]["M"] - 46.31) < 0.01, r["algorithm1"]
assert r["algorithm1"]["d_max"] == 2
print("check_paper: all six values as the paper states")
'
