// The task-space dynamics of the whole platform (plate, payload, twelve leg parts) against
// independent computations: the Simbody closed chain's inertia and statics, the plate-alone
// model for massless legs, and Lagrange's equations by finite differences.
#include "stewartlab/plant/task_space_terms.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "stewartlab/geometry/universal_joint.hpp"
#include "stewartlab/nominal/nominal_terms.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

PlantConditions with_payload(double leg_mass_scale) {
  PlantConditions c;
  c.leg_mass_scale.setConstant(leg_mass_scale);
  c.payload.mass = 300.0;
  c.payload.com_offset = Vec3(0.2, -0.1, 0.15);
  c.payload.inertia = Vec3(20.0, 30.0, 40.0).asDiagonal();
  c.payload.inertia(0, 1) = c.payload.inertia(1, 0) = 2.0;
  return c;
}

// The conditions every test runs on: the model's legs, scaled legs (alike, and each leg its own
// scale, as a study's per-leg draws give), and a payload.
std::vector<PlantConditions> cases() {
  PlantConditions per_leg = with_payload(1.0);
  per_leg.leg_mass_scale << 0.6, 1.4, 0.9, 1.2, 0.75, 1.05;
  return {PlantConditions{}, with_payload(0.7), with_payload(1.3), per_leg};
}

FullTerms terms_at(const PlantConditions& c, const Vec6& q, const Vec6& q_dot) {
  FullTerms t;
  full_terms(default_model(), c, q, q_dot, t);
  return t;
}

double kinetic_energy(const PlantConditions& c, const Vec6& q, const Vec6& q_dot) {
  const FullTerms t = terms_at(c, q, q_dot);
  return 0.5 * q_dot.dot(t.M * q_dot);
}

TEST(FullTerms, InertiaEqualsTheSimbodyClosedChain) {
  std::mt19937_64 rng(81);
  for (const PlantConditions& c : cases()) {
    const SimbodyPlant simbody(default_model(), c);
    for (int n = 0; n < 10; ++n) {
      const Vec6 q = testing::random_pose(rng, 0.4, 0.25);
      const Mat6 reference = simbody.task_inertia(q);
      const Mat6 M = terms_at(c, q, Vec6::Zero()).M;
      EXPECT_LT((M - reference).norm(), 1e-9 * reference.norm())
          << "pose " << q.transpose() << " scale " << c.leg_mass_scale.transpose() << "\n"
          << M - reference;
    }
  }
}

TEST(FullTerms, StaticForcesEqualTheSimbodyClosedChain) {
  std::mt19937_64 rng(82);
  for (const PlantConditions& c : cases()) {
    const SimbodyPlant simbody(default_model(), c);
    for (int n = 0; n < 5; ++n) {
      const Vec6 q = testing::random_pose(rng, 0.4, 0.25);
      const Vec6 reference = simbody.static_forces(q);
      const FullTerms t = terms_at(c, q, Vec6::Zero());
      const Vec6 f = t.J.transpose().partialPivLu().solve(t.G);
      EXPECT_LT((f - reference).norm(), 1e-9 * reference.norm()) << "pose " << q.transpose() << "\n"
                                                                 << f.transpose() << "\n"
                                                                 << reference.transpose();
    }
  }
}

TEST(FullTerms, MasslessLegsWithoutPayloadAreThePlateAlone) {
  PlantConditions c;
  c.leg_mass_scale.setZero();
  std::mt19937_64 rng(83);
  for (int n = 0; n < 20; ++n) {
    const Vec6 q = testing::random_pose(rng, 0.4, 0.25);
    const Vec6 q_dot = testing::random_vec6(rng, 1.0);
    NominalTerms nominal;
    nominal_terms(default_model(), q, q_dot, nominal);
    const FullTerms t = terms_at(c, q, q_dot);
    EXPECT_EQ(t.M, nominal.M0);
    EXPECT_EQ(t.C, nominal.C0);
    EXPECT_EQ(t.G, nominal.G0);
    EXPECT_EQ(t.J, nominal.J);
  }
}

TEST(FullTerms, LegsAddInertia) {
  // Not the trivial limit: with the model's legs M differs from M0 in every block.
  const Vec6 q = default_model().home_pose;
  NominalTerms nominal;
  nominal_terms(default_model(), q, Vec6::Zero(), nominal);
  const Mat6 extra = terms_at(PlantConditions{}, q, Vec6::Zero()).M - nominal.M0;
  const double translation = extra.topLeftCorner<3, 3>().norm();
  const double rotation = extra.bottomRightCorner<3, 3>().norm();
  EXPECT_GT(translation, 100.0);
  EXPECT_GT(rotation, 100.0);
}

TEST(FullTerms, MdotMinusTwoCIsSkewSymmetric) {
  // M_dot along the motion by central differences, M_dot = dM/dq . q_dot.
  std::mt19937_64 rng(84);
  const double h = 1e-6;
  for (const PlantConditions& c : cases()) {
    for (int n = 0; n < 10; ++n) {
      const Vec6 q = testing::random_pose(rng, 0.4, 0.25);
      const Vec6 q_dot = testing::random_vec6(rng, 1.0);
      const Mat6 M_dot =
          (terms_at(c, q + h * q_dot, q_dot).M - terms_at(c, q - h * q_dot, q_dot).M) / (2 * h);
      const Mat6 N = M_dot - 2.0 * terms_at(c, q, q_dot).C;
      EXPECT_LT((N + N.transpose()).norm(), 1e-6 * M_dot.norm()) << N + N.transpose();
    }
  }
}

TEST(FullTerms, VelocityForceFollowsLagrangesEquations) {
  // With q_ddot = 0, d/dt(dT/dq_dot) - dT/dq = M_dot q_dot - dT/dq must equal C q_dot; both
  // derivatives by central differences of T = 1/2 q_dot^T M q_dot.
  std::mt19937_64 rng(85);
  const double h = 1e-6;
  for (const PlantConditions& c : cases()) {
    for (int n = 0; n < 10; ++n) {
      const Vec6 q = testing::random_pose(rng, 0.4, 0.25);
      const Vec6 q_dot = testing::random_vec6(rng, 1.0);
      const Mat6 M_dot =
          (terms_at(c, q + h * q_dot, q_dot).M - terms_at(c, q - h * q_dot, q_dot).M) / (2 * h);
      Vec6 dT_dq;
      for (int k = 0; k < 6; ++k) {
        const Vec6 dq = h * Vec6::Unit(k);
        dT_dq[k] = (kinetic_energy(c, q + dq, q_dot) - kinetic_energy(c, q - dq, q_dot)) / (2 * h);
      }
      const Vec6 expected = M_dot * q_dot - dT_dq;
      const Vec6 Cq_dot = terms_at(c, q, q_dot).C * q_dot;
      EXPECT_LT((Cq_dot - expected).norm(), 1e-6 * expected.norm()) << Cq_dot.transpose() << "\n"
                                                                    << expected.transpose();
    }
  }
}

TEST(FullTerms, GravityIsTheGradientOfThePotential) {
  std::mt19937_64 rng(86);
  const double h = 1e-6;
  for (const PlantConditions& c : cases()) {
    const Vec6 q = testing::random_pose(rng, 0.4, 0.25);
    Vec6 dV_dq;
    for (int k = 0; k < 6; ++k) {
      const Vec6 dq = h * Vec6::Unit(k);
      dV_dq[k] =
          (terms_at(c, q + dq, Vec6::Zero()).energy - terms_at(c, q - dq, Vec6::Zero()).energy) /
          (2 * h);
    }
    const Vec6 G = terms_at(c, q, Vec6::Zero()).G;
    EXPECT_LT((G - dV_dq).norm(), 1e-7 * G.norm()) << G.transpose() << "\n" << dV_dq.transpose();
  }
}

TEST(FullDynamics, IsFullTermsWithTheVelocityForceAsAVector) {
  std::mt19937_64 rng(87);
  const LegPoints axes = universal_first_axes(default_model());
  for (const PlantConditions& c : cases()) {
    for (int n = 0; n < 10; ++n) {
      const Vec6 q = testing::random_pose(rng, 0.4, 0.25);
      const Vec6 q_dot = testing::random_vec6(rng, 1.0);
      const FullTerms t = terms_at(c, q, q_dot);
      FullDynamics d;
      LegKinematics kin;
      full_dynamics(default_model(), c, axes, q, q_dot, d, kin);
      const Vec6 Cq_dot = t.C * q_dot;
      EXPECT_LT((d.C_q_dot - Cq_dot).norm(), 1e-12 * Cq_dot.norm());
      EXPECT_EQ(d.M, t.M);
      EXPECT_EQ(d.G, t.G);
      EXPECT_EQ(platform_energy(default_model(), c, kin, q, q_dot, d.M), t.energy);
    }
  }
}

}  // namespace
}  // namespace stewartlab
