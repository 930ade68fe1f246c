// Property 1: eigenvalue bounds of M0 over a sampled workspace, checked against bounds derived
// independently from the singular values of Q and the plate's principal moments.
#include "stewartlab/nominal/inertia_bounds.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <iostream>

#include "stewartlab/geometry/rotation.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

TEST(InertiaBounds, AtHomeAlonePlateMassAndSmallestMoment) {
  // A box of zero width samples home only, where Q = R = I and M0 = diag(m, m, m, Ix, Iy, Iz).
  WorkspaceBox home_only;
  home_only.half_width.setZero();
  const InertiaBounds b = inertia_bounds(default_model(), home_only, 10, 1);
  EXPECT_EQ(b.poses, 10);
  EXPECT_NEAR(b.m_low, 304.485, 1e-9);
  EXPECT_NEAR(b.m_high, 1216.93, 1e-9);
}

TEST(InertiaBounds, Property1BoundsOverTheWorkspace) {
  const PlatformModel& model = default_model();
  const WorkspaceBox box;
  const InertiaBounds b = inertia_bounds(model, box, 20000, 7);
  std::cout << "Property 1 over home +- " << box.half_width.transpose() << ": m_low = " << b.m_low
            << ", m_high = " << b.m_high << " (" << b.poses << " reachable poses)\n";
  ::testing::Test::RecordProperty("m_low", std::to_string(b.m_low));
  ::testing::Test::RecordProperty("m_high", std::to_string(b.m_high));
  ASSERT_GT(b.poses, 1000);

  // Rayleigh: for M_rot = Q^T Iw Q, I_min s_min(Q)^2 <= eig <= I_max s_max(Q)^2. Q depends on
  // alpha and beta only: scan them on a grid over the box.
  const Vec3 moments = model.plate.inertia.diagonal();
  double s_min2 = 1e300, s_max2 = 0.0;
  for (int i = 0; i <= 60; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double a = box.half_width[3] * (i / 30.0 - 1.0);
      const double be = box.half_width[4] * (j / 30.0 - 1.0);
      // Squared singular values of Q are the eigenvalues of Q^T Q.
      const Mat3 Q = euler_rate_map(a, be);
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(Q.transpose() * Q, Eigen::EigenvaluesOnly);
      s_min2 = std::min(s_min2, eig.eigenvalues()[0]);
      s_max2 = std::max(s_max2, eig.eigenvalues()[2]);
    }
  }
  const double lower = std::min(model.plate.mass, moments.minCoeff() * s_min2);
  const double upper = std::max(model.plate.mass, moments.maxCoeff() * s_max2);
  EXPECT_GE(b.m_low, lower * (1 - 1e-9));
  EXPECT_LE(b.m_high, upper * (1 + 1e-9));
  // The samples near home must come close to home's own eigenvalues.
  EXPECT_LT(b.m_low, 304.485);
  EXPECT_GE(b.m_high, 1216.93 * (1 - 1e-12));
}

}  // namespace
}  // namespace stewartlab
