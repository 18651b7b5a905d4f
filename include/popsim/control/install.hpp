// The control layer's rate rules, installed into the rate-policy factory of the analysis layer
// (analysis/rate_policy.hpp): call once before running an engine with rate.policy =
// "predictive". The popsim program, the Python module and run_bench do; idempotent.
#pragma once

namespace popsim {

void install_control_policies();

}  // namespace popsim
