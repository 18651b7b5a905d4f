// Smith's storage function S-bar, its gradient and V-bar against hand-computed values, with
// x = (1/2, 1/4, 1/4), p = (1, 3, 2), rho = 1/4. Squared gains sum_j [p_j - p_i]_+^2 per
// strategy: (4 + 1, 0, 1) = (5, 0, 1).
#include "popsim/model/storage.hpp"

#include <gtest/gtest.h>

#include "popsim/model/protocol.hpp"

namespace popsim {
namespace {

const Vector kX = Vector{{0.5, 0.25, 0.25}};
const Vector kP = Vector{{1.0, 3.0, 2.0}};
constexpr double kRho = 0.25;

TEST(SmithStorage, Value) {
  // 1/2 rho sum_i x_i (squared gains)_i = 1/8 (1/2 * 5 + 1/4 * 0 + 1/4 * 1) = 11/32.
  EXPECT_DOUBLE_EQ(smith_storage(kX, kP, kRho), 11.0 / 32.0);
}

TEST(SmithStorage, VanishesWhenAllPayoffsAreEqual) {
  EXPECT_EQ(smith_storage(kX, Vector::Constant(3, 2.0), kRho), 0.0);
}

TEST(SmithStorage, Gradient) {
  // rho/2 (squared gains) = (5/8, 0, 1/8).
  const Vector g = smith_storage_gradient(kP, kRho);
  EXPECT_DOUBLE_EQ(g[0], 0.625);
  EXPECT_EQ(g[1], 0.0);
  EXPECT_DOUBLE_EQ(g[2], 0.125);
  // S-bar is linear in x for fixed p, so a unit step along e_k changes it by exactly g_k.
  for (Index k = 0; k < 3; ++k)
    EXPECT_DOUBLE_EQ(smith_storage(kX + Vector::Unit(3, k), kP, kRho) - smith_storage(kX, kP, kRho),
                     g[k]);
}

TEST(SmithVectorField, Value) {
  // V_1 = rho (0 - x_1 (2 + 1)) = -3/8; V_2 = rho (x_1 * 2 + x_3 * 1) = 5/16;
  // V_3 = rho (x_1 * 1 - x_3 * 1) = 1/16. They sum to 0: mass is conserved.
  const Vector v = smith_vector_field(kX, kP, kRho);
  EXPECT_DOUBLE_EQ(v[0], -0.375);
  EXPECT_DOUBLE_EQ(v[1], 0.3125);
  EXPECT_DOUBLE_EQ(v[2], 0.0625);
  EXPECT_NEAR(v.sum(), 0.0, 1e-15);
}

TEST(SmithVectorField, IsInflowMinusOutflowOfTheProtocol) {
  // V_i = sum_j x_j rho_ji - x_i sum_j rho_ij with rho_ij from Smith::switch_probabilities.
  const Matrix P = Protocol(Smith{kRho}).switch_probabilities(kX, kP);
  const Vector expected = P.transpose() * kX - kX.cwiseProduct(P.rowwise().sum());
  const Vector v = smith_vector_field(kX, kP, kRho);
  for (Index i = 0; i < 3; ++i) EXPECT_NEAR(v[i], expected[i], 1e-15);
}

}  // namespace
}  // namespace popsim
