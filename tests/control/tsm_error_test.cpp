// eq. (6)-(9): sig(), the singularity-free e_r of eq. (7) branch by branch, its continuity, and
// r_dot as the time derivative of r where e_r is the true derivative.
#include "stewartlab/control/tsm_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stewartlab {
namespace {

Vec6 v6(double a) { return Vec6::Constant(a); }

TEST(Sig, IsSignedPower) {
  Vec6 y;
  y << -8.0, -1.0, 0.0, 0.25, 1.0, 4.0;
  const Vec6 out = sig(y, 0.5);
  Vec6 expected;
  expected << -std::sqrt(8.0), -1.0, 0.0, 0.5, 1.0, 2.0;
  EXPECT_LT((out - expected).norm(), 1e-15);
}

TEST(SingularityFreeRate, EachBranchOfEq7) {
  const double alpha = 0.6, xi = 0.01;
  Vec6 e, e_dot;
  e << 0.5, -0.2, 0.005, -0.001, 0.3, 0.0;
  e_dot << 0.1, 0.4, -0.3, 0.2, 0.0, 0.0;
  const Vec6 e_r = singularity_free_rate(e, e_dot, alpha, xi);
  EXPECT_DOUBLE_EQ(e_r[0], alpha * std::pow(0.5, alpha - 1) * 0.1);  // |e| >= xi
  EXPECT_DOUBLE_EQ(e_r[1], alpha * std::pow(0.2, alpha - 1) * 0.4);
  EXPECT_DOUBLE_EQ(e_r[2], alpha * std::pow(xi, alpha - 1) * -0.3);  // |e| < xi
  EXPECT_DOUBLE_EQ(e_r[3], alpha * std::pow(xi, alpha - 1) * 0.2);
  EXPECT_EQ(e_r[4], 0.0);  // e_dot = 0
  EXPECT_EQ(e_r[5], 0.0);  // e = e_dot = 0
}

TEST(SingularityFreeRate, ContinuousAtTheXiBoundaryAndAtZeroRate) {
  const double alpha = 0.6, xi = 0.01, h = 1e-12;
  const Vec6 rate = v6(0.7);
  const Vec6 below = singularity_free_rate(v6(xi - h), rate, alpha, xi);
  const Vec6 above = singularity_free_rate(v6(xi + h), rate, alpha, xi);
  EXPECT_LT((below - above).cwiseAbs().maxCoeff(), 1e-8);
  // As e_dot -> 0 on either side of xi, e_r -> 0 = its value at e_dot = 0.
  for (double e : {0.3, 0.001}) {
    EXPECT_LT(singularity_free_rate(v6(e), v6(1e-12), alpha, xi).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(TsmError, RdotIsTheDerivativeOfROutsideXi) {
  // Along e(t) = e0 + t e_dot (|e| > xi), r(t) = q_dot^d - Lambda sig(e)^alpha: the central
  // difference of r equals r_dot (with q_ddot^d = 0).
  const double alpha = 0.6, xi = 1e-3, h = 1e-6;
  Vec6 Lambda;
  Lambda << 1.0, 2.0, 0.5, 1.5, 1.0, 3.0;
  Vec6 e0, e_dot;
  e0 << 0.2, -0.1, 0.05, -0.3, 0.01, 0.4;
  e_dot << 0.3, 0.2, -0.1, 0.05, -0.2, 0.1;
  Reference ref;
  TsmGains gains;
  gains.Lambda = Lambda;
  gains.alpha = alpha;
  gains.xi = xi;
  auto r_at = [&](double t) {
    Measurement m;
    m.q = e0 + t * e_dot;
    m.q_dot = e_dot;
    return tsm_error(m, ref, gains);
  };
  const Vec6 fd = (r_at(h).r - r_at(-h).r) / (2 * h);
  EXPECT_LT((r_at(0).r_dot - fd).cwiseAbs().maxCoeff(), 1e-7);
  // s = q_dot' - r = e_dot + Lambda sig(e)^alpha
  EXPECT_LT((r_at(0).s - (e_dot + Lambda.cwiseProduct(sig(e0, alpha)))).norm(), 1e-15);
}

}  // namespace
}  // namespace stewartlab
