// Inverse kinematics and the Jacobian against finite differences and the reference facts.
#include "stewartlab/geometry/leg_kinematics.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>

#include "stewartlab/geometry/rotation.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

TEST(LegKinematics, HomeLegLengthsAreTheDemosL) {
  // shared/reference/mathworks-stewart-plant.md: all six home lengths are 3.15380 m.
  const Vec6 l = leg_lengths(default_model(), default_model().home_pose);
  for (int i = 0; i < kLegCount; ++i) EXPECT_NEAR(l[i], 3.15380, 5e-6) << "leg " << i + 1;
}

TEST(LegKinematics, JacobianMatchesCentralDifferencesOfLegLengths) {
  std::mt19937_64 rng(10);
  const double h = 1e-6;
  for (int n = 0; n < 50; ++n) {
    const Vec6 q = testing::random_pose(rng);
    Mat6 fd;
    for (int k = 0; k < 6; ++k) {
      Vec6 dq = Vec6::Zero();
      dq[k] = h;
      fd.col(k) =
          (leg_lengths(default_model(), q + dq) - leg_lengths(default_model(), q - dq)) / (2 * h);
    }
    EXPECT_LT((jacobian(default_model(), q) - fd).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(LegKinematics, LegRatesEqualJTimesTaskRates) {
  // Independent rate: l_dot = d . d_dot / l with d_dot = p_dot + R_dot a, R_dot by differences.
  std::mt19937_64 rng(11);
  const PlatformModel& model = default_model();
  const double h = 1e-6;
  for (int n = 0; n < 50; ++n) {
    const Vec6 q = testing::random_pose(rng);
    const Vec6 q_dot = testing::random_vec6(rng, 0.5);
    auto R = [&](double t) {
      const Vec6 qt = q + t * q_dot;
      return rotation(qt[3], qt[4], qt[5]);
    };
    const Mat3 R_dot = (R(h) - R(-h)) / (2 * h);
    LegKinematics kin;
    leg_kinematics(model, q, kin);
    const Vec6 rates = kin.J * q_dot;
    for (int i = 0; i < kLegCount; ++i) {
      const Vec3 d_dot = q_dot.head<3>() + R_dot * model.top_points[i];
      EXPECT_NEAR(rates[i], kin.vector[i].dot(d_dot) / kin.length[i], 1e-8);
    }
  }
}

TEST(LegKinematics, AxesAreUnitAndPointFromBaseToTop) {
  LegKinematics kin;
  const PlatformModel& model = default_model();
  Vec6 q = model.home_pose;
  q << 0.1, -0.2, 2.1, 0.05, -0.1, 0.2;
  leg_kinematics(model, q, kin);
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_NEAR(kin.axis[i].norm(), 1.0, 1e-15);
    const Vec3 top = q.head<3>() + rotation(q[3], q[4], q[5]) * model.top_points[i];
    EXPECT_LT((model.base_points[i] + kin.length[i] * kin.axis[i] - top).norm(), 1e-14);
  }
}

TEST(ConditionNumber, FiniteAtHomeInfiniteWhenSingular) {
  const double home = condition_number(jacobian(default_model(), default_model().home_pose));
  EXPECT_GT(home, 1.0);
  EXPECT_LT(home, 100.0);
  Mat6 singular = Mat6::Identity();
  singular(5, 5) = 0.0;
  EXPECT_FALSE(condition_number(singular) < 1e300);
}

// The fast check decides as the SVD does: for matrices of condition numbers from 1 to 1e12
// (singular values set by hand), at bounds just below, at and just above each, and for singular
// and non-finite J.
TEST(ConditionNumber, FastCheckDecidesAsTheSvd) {
  std::mt19937_64 rng(5);
  auto random_orthogonal = [&] {
    Mat6 A;
    for (int j = 0; j < 6; ++j) A.col(j) = testing::random_vec6(rng);
    return Mat6(Eigen::HouseholderQR<Mat6>(A).householderQ());
  };
  for (double exponent = 0.0; exponent <= 12.0; exponent += 0.5) {
    const Mat6 U = random_orthogonal(), V = random_orthogonal();
    Vec6 sigma;
    sigma << 1.0, 0.7, 0.5, 0.3, 0.2, std::pow(10.0, -exponent);
    const Mat6 J = 3.0 * U * sigma.asDiagonal() * V;
    const double cond = condition_number(J);
    for (double bound : {0.5 * cond, 0.999 * cond, 1.001 * cond, 2.0 * cond, 1e6}) {
      EXPECT_EQ(condition_number_at_most(J, bound), cond <= bound)
          << "cond " << cond << ", bound " << bound;
    }
  }
  Mat6 singular = Mat6::Identity();
  singular(5, 5) = 0.0;
  EXPECT_FALSE(condition_number_at_most(singular, 1e300));
  Mat6 not_finite = Mat6::Identity();
  not_finite(2, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(condition_number_at_most(not_finite, 1e300));
}

TEST(Workspace, ReportsLegOutsideStroke) {
  LegKinematics kin;
  Vec6 q = default_model().home_pose;
  q[2] = 4.6;  // far too high: every leg longer than 4.73 m
  leg_kinematics(default_model(), q, kin);
  const auto violation = workspace_violation(default_model(), kin);
  ASSERT_TRUE(violation.has_value());
  EXPECT_NE(violation->find("outside the stroke"), std::string::npos) << *violation;
  leg_kinematics(default_model(), default_model().home_pose, kin);
  EXPECT_FALSE(workspace_violation(default_model(), kin).has_value());
}

}  // namespace
}  // namespace stewartlab
