// Game analysis against hand-computed values. Every expected number is derived in the comment
// beside it.
#include "popsim/analysis/analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace popsim {
namespace {

void expect_vector_near(const Vector& actual, const Vector& expected, double tolerance) {
  ASSERT_EQ(actual.size(), expected.size());
  for (Index i = 0; i < actual.size(); ++i)
    EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

// ---- Contractivity ----

TEST(Contractivity, PaperRpsIsContractiveWithEigenvalueMinusOneHalf) {
  // A + A^T = (b - a)(11^T - I), and 11^T z = 0 on the tangent space, so the symmetric part
  // acts there as -(b - a)/2 = -1/2 (a = 1, b = 2) in every direction.
  const Contractivity c = contractivity(Game::rps(1.0, 2.0));
  EXPECT_TRUE(c.contractive);
  EXPECT_TRUE(c.exact);
  EXPECT_NEAR(c.eigenvalue, -0.5, 1e-12);
}

TEST(Contractivity, RpsWithLargerLossIsNotContractive) {
  // Same algebra with a = 2, b = 1: eigenvalue (a - b)/2 = +1/2 (the paper needs b >= a).
  const Contractivity c = contractivity(Game::rps(2.0, 1.0));
  EXPECT_FALSE(c.contractive);
  EXPECT_NEAR(c.eigenvalue, 0.5, 1e-12);
}

TEST(Contractivity, ZeroSumRpsIsContractiveAtTheBoundary) {
  // a = b: the symmetric part vanishes on the tangent space, eigenvalue 0 (still contractive,
  // the definition is a non-strict inequality).
  const Contractivity c = contractivity(Game::rps(1.0, 1.0));
  EXPECT_TRUE(c.contractive);
  EXPECT_NEAR(c.eigenvalue, 0.0, 1e-12);
}

TEST(Contractivity, ToleranceScalesWithThePayoffs) {
  // A = (10^6 / 3) 11^T plus a skew pair: the exact tangent eigenvalue is 0 (11^T z = 0, skew
  // parts vanish in z^T A z), but rounding leaves about 4e-11 > 1e-12 (measured), which must
  // not flip the verdict for payoffs of this size (B ~ 2.3e6).
  Matrix A = Matrix::Constant(7, 7, 1e6 / 3.0);
  A(0, 1) += 3e5;
  A(1, 0) -= 3e5;
  const Contractivity c = contractivity(Game::matrix(A, Vector()));
  EXPECT_TRUE(c.contractive);
  EXPECT_NEAR(c.eigenvalue, 0.0, 1e-9);
}

TEST(Contractivity, IgnoresTheNormalDirection) {
  // A = 11^T (everybody gains from crowding): z^T A z = (sum z)^2 = 0 on the tangent space,
  // although A itself has eigenvalue 3. P A P would be 0 too, but so would be a spurious
  // eigenvalue along 1; the compressed form has only the true ones, all 0.
  const Contractivity c = contractivity(Game::matrix(Matrix::Ones(3, 3), Vector()));
  EXPECT_TRUE(c.contractive);
  EXPECT_NEAR(c.eigenvalue, 0.0, 1e-12);
  // A = -11^T + 2I: tangent eigenvalue exactly 2 (the -11^T part vanishes there).
  const Matrix A = 2.0 * Matrix::Identity(3, 3) - Matrix::Ones(3, 3);
  EXPECT_NEAR(contractivity(Game::matrix(A, Vector())).eigenvalue, 2.0, 1e-12);
}

TEST(Contractivity, CongestionWithExponentOneIsExact) {
  // DF = -diag(beta) = -diag(1, 1, 2); on the tangent space the largest value of
  // z^T DF z / |z|^2 is -1, reached at z = (1, -1, 0) (interlacing: between the two largest
  // diagonal entries, both -1).
  const Game game = Game::congestion(Vector{{1.0, 2.0, 0.5}}, Vector{{1.0, 1.0, 2.0}}, 1.0);
  const Contractivity c = contractivity(game);
  EXPECT_TRUE(c.contractive);
  EXPECT_TRUE(c.exact);
  EXPECT_NEAR(c.eigenvalue, -1.0, 1e-12);
}

TEST(Contractivity, NonlinearCongestionUsesTheLatticeSample) {
  // DF = -diag(2 x1, 8 x2, 2 x3) for exponent 2: the compressed eigenvalue is <= 0 and equals
  // 0 at x = 0, which the sample contains. Sample size: the lattice k/m, sum k <= m, has
  // C(m + 3, 3) points; the largest m with C(m + 3, 3) + 2 <= 5000 is 29 (C(32, 3) = 4960),
  // plus the barycenter and half of it.
  const Game game = Game::congestion(Vector{{0.0, 0.0, 0.0}}, Vector{{1.0, 4.0, 1.0}}, 2.0);
  const Contractivity c = contractivity(game);
  EXPECT_TRUE(c.contractive);
  EXPECT_FALSE(c.exact);
  EXPECT_NEAR(c.eigenvalue, 0.0, 1e-12);
  EXPECT_EQ(c.sample_size, 4962);
}

TEST(Contractivity, OneStrategyIsTriviallyContractive) {
  // The tangent space of a one-point simplex is {0}.
  const Contractivity c = contractivity(Game::matrix(Matrix{{5.0}}, Vector()));
  EXPECT_TRUE(c.contractive);
  EXPECT_EQ(c.eigenvalue, 0.0);
}

// ---- Nash equilibria ----

TEST(Nash, PaperRpsHasTheUniqueEquilibriumAtTheBarycenter) {
  // Pure states fail (at e_1, p = (0, 2, -1)); on a two-strategy face, e.g. x = (t, 1 - t, 0),
  // p_1 = p_2 needs -(1 - t) = 2t, t = -1 < 0; only the full support remains: 1/3 each.
  const NashResult result = find_nash_equilibria(Game::rps(1.0, 2.0));
  EXPECT_TRUE(result.exhaustive);
  EXPECT_EQ(result.method, "support enumeration");
  ASSERT_EQ(result.equilibria.size(), 1u);
  expect_vector_near(result.equilibria[0], Vector::Constant(3, 1.0 / 3.0), 1e-15);
}

TEST(Nash, CoordinationGameHasTwoPureAndOneMixedEquilibrium) {
  // F = (x1, 2 x2): both pure states, and p1 = p2 at x1 = 2 x2, i.e. (2/3, 1/3).
  const Game game = Game::matrix(Matrix{{1.0, 0.0}, {0.0, 2.0}}, Vector());
  const auto equilibria = nash_equilibria(game);
  ASSERT_EQ(equilibria.size(), 3u);  // decreasing lexicographic order
  expect_vector_near(equilibria[0], Vector{{1.0, 0.0}}, 0.0);
  expect_vector_near(equilibria[1], Vector{{2.0 / 3.0, 1.0 / 3.0}}, 1e-15);
  expect_vector_near(equilibria[2], Vector{{0.0, 1.0}}, 0.0);
  // Not contractive: the tangent direction (1, -1)/sqrt 2 gives (1 + 2)/2 = 3/2.
  EXPECT_NEAR(contractivity(game).eigenvalue, 1.5, 1e-12);
}

TEST(Nash, WeaklyDominatedStrategyCanStillBeAnEquilibrium) {
  // F = (x1 + x2, x2): p1 - p2 = x1 >= 0, strategy 2 is weakly dominated. (1, 0): p = (1, 0),
  // an equilibrium. (0, 1): p = (1, 1), also one. Interior: p1 = p2 needs x1 = 0. The full
  // support's system returns (0, 1) again, which must be reported once.
  const Game game = Game::matrix(Matrix{{1.0, 1.0}, {0.0, 1.0}}, Vector());
  const auto equilibria = nash_equilibria(game);
  ASSERT_EQ(equilibria.size(), 2u);
  expect_vector_near(equilibria[0], Vector{{1.0, 0.0}}, 0.0);
  expect_vector_near(equilibria[1], Vector{{0.0, 1.0}}, 0.0);
}

TEST(Nash, StrictlyDominatedStrategyIsNeverUsed) {
  // F = (2, x1, 1), i.e. A = [[0,0,0],[1,0,0],[0,0,0]] and c = (2, 0, 1): p2 = x1 <= 1 < 2 and
  // p3 = 1 < 2 everywhere, so the unique equilibrium is e_1.
  const Game game = Game::matrix(Matrix{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}, Vector{{2.0, 0.0, 1.0}});
  const auto equilibria = nash_equilibria(game);
  ASSERT_EQ(equilibria.size(), 1u);
  expect_vector_near(equilibria[0], Vector{{1.0, 0.0, 0.0}}, 0.0);
}

TEST(Nash, DegenerateGameReportsOneRepresentativePerFace) {
  // F = 0: every state is an equilibrium. Each support's system is consistent; singular ones
  // give the solution nearest the face's barycenter: e_1, e_2 and (1/2, 1/2).
  const auto equilibria = nash_equilibria(Game::matrix(Matrix::Zero(2, 2), Vector()));
  ASSERT_EQ(equilibria.size(), 3u);
  expect_vector_near(equilibria[0], Vector{{1.0, 0.0}}, 0.0);
  expect_vector_near(equilibria[1], Vector{{0.5, 0.5}}, 1e-15);
  expect_vector_near(equilibria[2], Vector{{0.0, 1.0}}, 0.0);
}

TEST(Nash, CongestionGameByExtragradientEqualizesPayoffsOnTheSupport) {
  // Costs alpha_i + beta_i x_i = L on the support. All three: x = (L-1, L-2, (L-0.5)/2) sums
  // to 1 at L = 1.7, x2 < 0. Without strategy 2: 1.5 L - 1.25 = 1, L = 1.5, x = (0.5, 0, 0.5);
  // strategy 2 costs 2 > 1.5 there.
  const Game game = Game::congestion(Vector{{1.0, 2.0, 0.5}}, Vector{{1.0, 1.0, 2.0}}, 1.0);
  const NashResult result = find_nash_equilibria(game);
  EXPECT_EQ(result.method, "extragradient");
  EXPECT_TRUE(result.exhaustive);  // beta > 0: strictly monotone, unique
  ASSERT_EQ(result.equilibria.size(), 1u);
  const Vector& x = result.equilibria[0];
  expect_vector_near(x, Vector{{0.5, 0.0, 0.5}}, 1e-12);
  const Vector p = game.payoff(x);
  EXPECT_NEAR(p[0], -1.5, 1e-12);
  EXPECT_NEAR(p[2], -1.5, 1e-12);
  EXPECT_LT(p[1], p[0]);
}

TEST(Nash, RationalEquilibriaAreReportedAsTheirFractions) {
  // Four sites, costs alpha_i + beta_i x_i: without site 3, 1 + 2 x1 = 1.5 + x2 = 0.5 + 4 x4 = L
  // with mass 1 gives L = 25/14, x = (11/28, 2/7, 0, 9/28); site 3 costs 2 > L. The search
  // alone left 1e-14 of noise (0.3928571428571235); the fractions are exact.
  const Game game =
      Game::congestion(Vector{{1.0, 1.5, 2.0, 0.5}}, Vector{{2.0, 1.0, 3.0, 4.0}}, 1.0);
  const auto equilibria = nash_equilibria(game);
  ASSERT_EQ(equilibria.size(), 1u);
  EXPECT_EQ(equilibria[0], (Vector{{11.0 / 28.0, 2.0 / 7.0, 0.0, 9.0 / 28.0}}));
  // The same by support enumeration: F = A x + c with A = -diag(beta), c = -alpha.
  const Game linear = Game::matrix(-Matrix(Vector{{2.0, 1.0, 3.0, 4.0}}.asDiagonal()),
                                   -Vector{{1.0, 1.5, 2.0, 0.5}});
  const auto enumerated = nash_equilibria(linear);
  ASSERT_EQ(enumerated.size(), 1u);
  EXPECT_EQ(enumerated[0], equilibria[0]);
}

TEST(Nash, IrrationalEquilibriaAreLeftAsSolved) {
  // Costs x1^2 = 2 x2^2: x1 = sqrt(2) x2, x2 = 1 / (1 + sqrt 2); no fraction solves it.
  const Game game = Game::congestion(Vector{{0.0, 0.0}}, Vector{{1.0, 2.0}}, 2.0);
  const auto equilibria = nash_equilibria(game);
  ASSERT_EQ(equilibria.size(), 1u);
  const double x2 = 1.0 / (1.0 + std::sqrt(2.0));
  expect_vector_near(equilibria[0], Vector{{1.0 - x2, x2}}, 1e-12);
}

TEST(Nash, NonlinearCongestionGame) {
  // Costs x1^2 = 4 x2^2: x1 = 2 x2, so (2/3, 1/3).
  const Game game = Game::congestion(Vector{{0.0, 0.0}}, Vector{{1.0, 4.0}}, 2.0);
  const auto equilibria = nash_equilibria(game);
  ASSERT_EQ(equilibria.size(), 1u);
  expect_vector_near(equilibria[0], Vector{{2.0 / 3.0, 1.0 / 3.0}}, 1e-12);
}

TEST(Nash, LargeLinearGameUsesExtragradient) {
  // n = 12 > 10: F = -x + c with c_i = i / 100 (i = 0..11). Equal payoffs c_i - x_i = v with
  // sum x = 1: x_i = c_i - v, 0.66 - 12 v = 1, v = -0.34/12, so x_i = i/100 + 0.34/12 > 0.
  const Index n = 12;
  Vector c(n), expected(n);
  for (Index i = 0; i < n; ++i) {
    c[i] = static_cast<double>(i) / 100.0;
    expected[i] = c[i] + 0.34 / 12.0;
  }
  const NashResult result = find_nash_equilibria(Game::matrix(-Matrix::Identity(n, n), c));
  EXPECT_EQ(result.method, "extragradient");
  EXPECT_TRUE(result.exhaustive);  // strictly contractive: eigenvalue -1
  ASSERT_EQ(result.equilibria.size(), 1u);
  expect_vector_near(result.equilibria[0], expected, 1e-12);
}

TEST(Nash, OneStrategy) {
  const auto equilibria = nash_equilibria(Game::matrix(Matrix{{-3.0}}, Vector{{1.0}}));
  ASSERT_EQ(equilibria.size(), 1u);
  EXPECT_EQ(equilibria[0][0], 1.0);
}

TEST(Nash, GapAndCheck) {
  // Paper RPS at e_1: p = (0, 2, -1), gap = 2 - 0 = 2.
  const Game game = Game::rps(1.0, 2.0);
  EXPECT_DOUBLE_EQ(nash_gap(game, Vector{{1.0, 0.0, 0.0}}), 2.0);
  EXPECT_TRUE(is_nash_equilibrium(game, Vector::Constant(3, 1.0 / 3.0)));
  EXPECT_FALSE(is_nash_equilibrium(game, Vector{{1.0, 0.0, 0.0}}));
  EXPECT_FALSE(is_nash_equilibrium(game, Vector{{0.5, 0.5, 0.5}}));  // not on the simplex
  EXPECT_FALSE(is_nash_equilibrium(game, Vector{{0.5, 0.5}}));       // wrong size
}

TEST(Nash, ProjectionOntoTheSimplex) {
  // (0.6, 0.5, -1): tau = (0.6 + 0.5 - 1)/2 = 0.05 keeps the two largest, giving (0.55, 0.45, 0).
  expect_vector_near(project_to_simplex(Vector{{0.6, 0.5, -1.0}}), Vector{{0.55, 0.45, 0.0}},
                     1e-15);
  expect_vector_near(project_to_simplex(Vector{{0.5, 0.5, 0.5}}), Vector::Constant(3, 1.0 / 3.0),
                     1e-15);
  expect_vector_near(project_to_simplex(Vector{{3.0, 0.0, 0.0}}), Vector{{1.0, 0.0, 0.0}}, 0.0);
}

// ---- Admissible revision scale ----

TEST(AdmissibleScale, SmithOnPaperRpsIsExactlyOneQuarter) {
  // At the vertex e_1, p = (0, 2, -1): from strategy 3, sum_j [p_j + 1]_+ = 1 + 3 = 4, the
  // largest over the vertices (e_2, e_3 are rotations; at 0, p = 0). rho_max = 1/4.
  const AdmissibleScale s = admissible_scale(Game::rps(1.0, 2.0), Protocol(Smith{0.25}));
  EXPECT_TRUE(s.exact);
  EXPECT_EQ(s.value, 0.25);
  EXPECT_EQ(largest_admissible_scale(Game::rps(1.0, 2.0), Protocol(Smith{0.1})), 0.25);
}

TEST(AdmissibleScale, SmithOnGeneralRps) {
  // At e_1, p = (0, b, -a): from strategy 3, a + (a + b) = 2a + b; from 1 only b. By symmetry
  // the same at e_2, e_3, and 0 at x = 0. rho_max = 1 / (2a + b) = 1/7 for a = 2, b = 3.
  EXPECT_DOUBLE_EQ(largest_admissible_scale(Game::rps(2.0, 3.0), Protocol(Smith{})), 1.0 / 7.0);
}

TEST(AdmissibleScale, SmithWithConstantPayoffs) {
  // F = c = (1, 0, 3): from strategy 2, [1]_+ + [3]_+ = 4, so 1/4. F = 0: nothing to bound.
  const Game constant = Game::matrix(Matrix::Zero(3, 3), Vector{{1.0, 0.0, 3.0}});
  EXPECT_EQ(largest_admissible_scale(constant, Protocol(Smith{})), 0.25);
  const Game zero = Game::matrix(Matrix::Zero(3, 3), Vector());
  EXPECT_EQ(largest_admissible_scale(zero, Protocol(Smith{})),
            std::numeric_limits<double>::infinity());
}

TEST(AdmissibleScale, SmithOnCongestionIsExactAtTheVertices) {
  // At e_2, p = -(1, 3, 0.5): from strategy 2, [2]_+ + [2.5]_+ = 4.5, the largest (e_1: 1.5,
  // e_3: 2, 0: 2.5). rho_max = 1/4.5 = 2/9.
  const Game game = Game::congestion(Vector{{1.0, 2.0, 0.5}}, Vector{{1.0, 1.0, 2.0}}, 1.0);
  const AdmissibleScale s = admissible_scale(game, Protocol(Smith{}));
  EXPECT_TRUE(s.exact);
  EXPECT_DOUBLE_EQ(s.value, 2.0 / 9.0);
}

TEST(AdmissibleScale, BnnOnPaperRpsIsOneHalf) {
  // At e_1, p = (0, 2, -1) and pbar = 0: from strategy 3, [0]_+ + [2]_+ = 2. For x = s u the row
  // sum is convex in s with value 0 at s -> 0 (p -> 0), and a 600-step grid of the simplex found
  // nothing above 2, so rho_max = 1/2 (estimated from a sample, not claimed exact).
  const AdmissibleScale s = admissible_scale(Game::rps(1.0, 2.0), Protocol(Bnn{}));
  EXPECT_FALSE(s.exact);
  EXPECT_NEAR(s.value, 0.5, 1e-9);
  EXPECT_LE(s.value, 0.5);  // never above the hand-computed bound from e_1
}

TEST(AdmissibleScale, BnnWithConstantPayoffs) {
  // F = c = (1, 0, 3): pbar = u.c >= 0 = min c, so the row sum sum_{j != i} [c_j - pbar]_+ is at
  // most 1 + 3 = 4, reached when everybody in the game plays 2 (pbar = 0). rho_max = 1/4.
  const Game game = Game::matrix(Matrix::Zero(3, 3), Vector{{1.0, 0.0, 3.0}});
  EXPECT_NEAR(largest_admissible_scale(game, Protocol(Bnn{})), 0.25, 1e-12);
  // Equal payoffs: no excess payoff anywhere (nobody in the game at x = 0 does not count).
  const Game flat = Game::matrix(Matrix::Zero(3, 3), Vector::Constant(3, 5.0));
  EXPECT_EQ(largest_admissible_scale(flat, Protocol(Bnn{})),
            std::numeric_limits<double>::infinity());
}

TEST(AdmissibleScale, PairwiseOnPaperRpsIsOne) {
  // At e_1 (all in the game play 1), p = (0, 2, -1): from strategy 3, x_1 [0 + 1]_+ = 1. The
  // row sum sum_j u_j [p_j - p_i]_+ is an average of gains, at most max_j [p_j - p_i]_+; a
  // 600-step grid found nothing above 1.
  const AdmissibleScale s = admissible_scale(Game::rps(1.0, 2.0), Protocol(Pairwise{}));
  EXPECT_NEAR(s.value, 1.0, 1e-9);
  EXPECT_LE(s.value, 1.0);
}

TEST(AdmissibleScale, LogitIsAlwaysAdmissible) {
  EXPECT_EQ(largest_admissible_scale(Game::rps(1.0, 2.0), Protocol(Logit{0.1})),
            std::numeric_limits<double>::infinity());
}

TEST(AdmissibleScale, OneStrategyNeverSwitches) {
  const Game game = Game::matrix(Matrix{{2.0}}, Vector{{1.0}});
  EXPECT_EQ(largest_admissible_scale(game, Protocol(Smith{})),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(largest_admissible_scale(game, Protocol(Bnn{})),
            std::numeric_limits<double>::infinity());
}

TEST(AdmissibleScale, RelativeToleranceAcceptsDecimalRounding) {
  EXPECT_TRUE(scale_is_admissible(0.3333333333333333, 1.0 / 3.0));
  EXPECT_TRUE(scale_is_admissible(0.25, 0.25));
  EXPECT_FALSE(scale_is_admissible(0.2500001, 0.25));
  EXPECT_TRUE(scale_is_admissible(1e6, std::numeric_limits<double>::infinity()));
}

// ---- Everything together: the paper's Fig. 1 setting ----

TEST(Analyze, PaperGame) {
  const GameAnalysis a =
      analyze(Game::rps(1.0, 2.0), Protocol(Smith{0.25}), Delays::abs_diff(3, 1.0));
  EXPECT_EQ(a.n, 3);
  EXPECT_TRUE(a.contractivity.contractive);
  EXPECT_NEAR(a.B, std::sqrt(7.0), 1e-12);
  ASSERT_EQ(a.nash_equilibria.size(), 1u);
  EXPECT_EQ(a.rho_max, 0.25);
  EXPECT_TRUE(a.rho_admissible);
  EXPECT_TRUE(a.algorithm1_applies);
  // M = (1 + 2 (1/4) sqrt 7 sqrt 3) * 3 * sqrt(3^2 + 2^2 + 3^2) = (1 + sqrt(21)/2) 3 sqrt 22.
  EXPECT_NEAR(a.M, (1.0 + std::sqrt(21.0) / 2.0) * 3.0 * std::sqrt(22.0), 1e-12);
  EXPECT_NEAR(a.M, 46.31, 0.01);
  EXPECT_EQ(a.d_max, 2.0);
}

TEST(Analyze, InadmissibleScaleAndOtherProtocols) {
  const Game game = Game::rps(1.0, 2.0);
  const Delays delays = Delays::abs_diff(3, 1.0);
  EXPECT_FALSE(analyze(game, Protocol(Smith{0.3}), delays).rho_admissible);
  const GameAnalysis logit = analyze(game, Protocol(Logit{0.1}), delays);
  EXPECT_TRUE(logit.rho_admissible);
  EXPECT_FALSE(logit.algorithm1_applies);
  EXPECT_EQ(logit.M, 0.0);
}

}  // namespace
}  // namespace popsim

namespace popsim {
namespace {

// ---- A game given as a function (the Python module's Game.from_callable) ----

TEST(CallableGame, SampledAnalysisOfRpsAgreesWithTheExactOne) {
  // The same F as the built-in rps, with DF left to central differences: every number comes
  // from samples and differences, and is the exact one up to their rounding.
  const Game exact = Game::rps(1.0, 2.0);
  const Matrix A = std::get<LinearGame>(exact.model()).A;
  const Game sampled = Game::callable(3, [A](const Vector& x, Vector& p) { p = A * x; });
  const Protocol smith{Smith{}};
  const GameAnalysis e = analyze(exact, smith, Delays::abs_diff(3, 1.0));
  const GameAnalysis s = analyze(sampled, smith, Delays::abs_diff(3, 1.0));
  EXPECT_FALSE(s.contractivity.exact);
  EXPECT_NEAR(s.contractivity.eigenvalue, e.contractivity.eigenvalue, 1e-6);
  EXPECT_TRUE(s.contractivity.contractive);
  EXPECT_NEAR(s.B, e.B, 1e-6 * e.B);  // ||A||_2, reached at every state
  EXPECT_EQ(s.nash_method, "extragradient");
  EXPECT_FALSE(s.nash_exhaustive);  // sampled contractivity proves no uniqueness
  ASSERT_EQ(s.nash_equilibria.size(), 1u);
  expect_vector_near(s.nash_equilibria[0], Vector::Constant(3, 1.0 / 3.0), 1e-8);
  EXPECT_FALSE(s.rho_max_exact);
  EXPECT_NEAR(s.rho_max, e.rho_max, 1e-9);  // the sample holds the vertices, where it peaks
}

}  // namespace
}  // namespace popsim
