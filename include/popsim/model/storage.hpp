// The paper's delta-storage function of the Smith protocol, divided by lambda (S-bar), its
// gradient in x and the rate-free vector field V-bar (paper eq. 2, 5 and section III).
#pragma once

#include "popsim/core/types.hpp"
#include "popsim/model/rate/observation.hpp"

namespace popsim {

// S_bar(x, p) = 1/2 sum_i sum_j x_i rho [p_j - p_i]_+^2
double smith_storage(const Vector& x, const Vector& p, double rho);

// dS_bar/dx_k = rho/2 sum_j [p_j - p_k]_+^2
Vector smith_storage_gradient(const Vector& p, double rho);

// V_bar_i = sum_j x_j rho [p_i - p_j]_+ - x_i sum_j rho [p_j - p_i]_+
Vector smith_vector_field(const Vector& x, const Vector& p, double rho);

// The same for what a policy observes: of its one population, or summed block by block when the
// observation holds several populations (Observation::layout): S-bar is then the sum of the
// populations' storage functions, and its gradient and V-bar are their blocks side by side.
double observed_storage(const Observation& obs, double rho);
Vector observed_storage_gradient(const Observation& obs, double rho);
Vector observed_vector_field(const Observation& obs, double rho);

}  // namespace popsim
