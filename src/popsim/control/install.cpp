#include "popsim/control/install.hpp"

#include "popsim/analysis/rate_policy.hpp"
#include "popsim/control/predictive.hpp"

namespace popsim {

void install_control_policies() {
  install_rate_rule_factory(PredictiveSpec::kName, &make_predictive_rule);
}

}  // namespace popsim
