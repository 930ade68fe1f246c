// M0, C0, G0 of the plate against independent computations: the kinetic energy from R_dot R^T
// (not from Q), Lagrange's equations by finite differences, and the potential energy.
#include "stewartlab/nominal/nominal_terms.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

// Kinetic energy of the plate at (q, q_dot) with w from R_dot R^T; R_dot by the product rule on
// R = Rx Ry Rz (d/dt Rx(a) = Rx(a) skew(ex) a_dot), which never uses Q.
double kinetic_energy(const Vec6& q, const Vec6& q_dot) {
  using Eigen::AngleAxisd;
  const RigidBody& plate = default_model().plate;
  const Mat3 Rx = AngleAxisd(q[3], Vec3::UnitX()).toRotationMatrix();
  const Mat3 Ry = AngleAxisd(q[4], Vec3::UnitY()).toRotationMatrix();
  const Mat3 Rz = AngleAxisd(q[5], Vec3::UnitZ()).toRotationMatrix();
  auto hat = [](const Vec3& a) {
    return (Mat3() << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0).finished();
  };
  const Mat3 R = Rx * Ry * Rz;
  const Mat3 R_dot = Rx * hat(Vec3::UnitX()) * Ry * Rz * q_dot[3] +
                     Rx * Ry * hat(Vec3::UnitY()) * Rz * q_dot[4] +
                     Rx * Ry * Rz * hat(Vec3::UnitZ()) * q_dot[5];
  const Mat3 W = R_dot * R.transpose();
  const Vec3 w(W(2, 1), W(0, 2), W(1, 0));
  const Mat3 Iw = R * plate.inertia * R.transpose();
  return 0.5 * plate.mass * q_dot.head<3>().squaredNorm() + 0.5 * w.dot(Iw * w);
}

NominalTerms terms_at(const Vec6& q, const Vec6& q_dot) {
  NominalTerms t;
  nominal_terms(default_model(), q, q_dot, t);
  return t;
}

// dM0/dt along q_dot by central differences.
Mat6 M0_dot(const Vec6& q, const Vec6& q_dot) {
  const double h = 1e-6;
  return (terms_at(q + h * q_dot, q_dot).M0 - terms_at(q - h * q_dot, q_dot).M0) / (2 * h);
}

TEST(NominalTerms, M0GivesTheKineticEnergy) {
  std::mt19937_64 rng(30);
  for (int n = 0; n < 100; ++n) {
    const Vec6 q = testing::random_pose(rng);
    const Vec6 q_dot = testing::random_vec6(rng, 1.0);
    const NominalTerms t = terms_at(q, q_dot);
    EXPECT_LT((t.M0 - t.M0.transpose()).norm(), 1e-10);
    const double T = kinetic_energy(q, q_dot);
    EXPECT_NEAR(0.5 * q_dot.dot(t.M0 * q_dot), T, 1e-12 * T);
  }
}

TEST(NominalTerms, C0QdotIsLagrangesVelocityTerm) {
  // d/dt dT/dq_dot - dT/dq = M0 q_ddot + (M0_dot q_dot - dT/dq): so C0 q_dot = M0_dot q_dot -
  // dT/dq.
  std::mt19937_64 rng(31);
  const double h = 1e-5;
  for (int n = 0; n < 100; ++n) {
    const Vec6 q = testing::random_pose(rng);
    const Vec6 q_dot = testing::random_vec6(rng, 1.0);
    Vec6 dT_dq;
    for (int k = 0; k < 6; ++k) {
      Vec6 dq = Vec6::Zero();
      dq[k] = h;
      dT_dq[k] = (kinetic_energy(q + dq, q_dot) - kinetic_energy(q - dq, q_dot)) / (2 * h);
    }
    const Vec6 expected = M0_dot(q, q_dot) * q_dot - dT_dq;
    const Vec6 actual = terms_at(q, q_dot).C0 * q_dot;
    EXPECT_LT((actual - expected).norm(), 1e-7 * (1.0 + expected.norm()))
        << "actual " << actual.transpose() << "\nexpected " << expected.transpose();
  }
}

TEST(NominalTerms, Property2M0dotMinus2C0IsSkewSymmetric) {
  std::mt19937_64 rng(32);
  for (int n = 0; n < 200; ++n) {
    const Vec6 q = testing::random_pose(rng);
    const Vec6 q_dot = testing::random_vec6(rng, 2.0);
    const Vec6 x = testing::random_vec6(rng, 1.0);
    const Mat6 N = M0_dot(q, q_dot) - 2.0 * terms_at(q, q_dot).C0;
    const double scale = N.norm() * x.squaredNorm();
    EXPECT_LT(std::abs(x.dot(N * x)), 1e-7 * scale);
    EXPECT_LT((N + N.transpose()).norm(), 1e-7 * N.norm());
  }
}

TEST(NominalTerms, G0IsTheGradientOfThePotentialEnergy) {
  const PlatformModel& model = default_model();
  auto V = [&](const Vec6& q) { return -model.plate.mass * model.gravity.dot(q.head<3>()); };
  std::mt19937_64 rng(33);
  const double h = 1e-5;
  for (int n = 0; n < 20; ++n) {
    const Vec6 q = testing::random_pose(rng);
    Vec6 grad;
    for (int k = 0; k < 6; ++k) {
      Vec6 dq = Vec6::Zero();
      dq[k] = h;
      grad[k] = (V(q + dq) - V(q - dq)) / (2 * h);
    }
    EXPECT_LT((terms_at(q, Vec6::Zero()).G0 - grad).norm(), 1e-6);
  }
  // The weight of the plate, m g = 11938 N, along +Z.
  EXPECT_NEAR(terms_at(model.home_pose, Vec6::Zero()).G0[2], 1216.93 * 9.81, 1e-9);
}

TEST(NominalTerms, StaticForcesOfThePlateAloneAtHome) {
  // shared/reference/mathworks-stewart-plant.md: J^T f = G for the plate at home gives about
  // 3137.5 N per leg (the demo's own static solve).
  const NominalTerms t = terms_at(default_model().home_pose, Vec6::Zero());
  const Vec6 f = t.J.transpose().partialPivLu().solve(t.G0);
  for (int i = 0; i < kLegCount; ++i) EXPECT_NEAR(f[i], 3137.5, 0.5) << "leg " << i + 1;
}

TEST(NominalTerms, JIsTheLegJacobian) {
  std::mt19937_64 rng(34);
  const Vec6 q = testing::random_pose(rng);
  EXPECT_EQ(terms_at(q, Vec6::Zero()).J, jacobian(default_model(), q));
}

}  // namespace
}  // namespace stewartlab
