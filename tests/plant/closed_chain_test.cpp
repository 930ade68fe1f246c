// The Simbody closed chain: assembly, statics and task-space inertia against independent
// computations (the nominal model's J^-T G0 and M0 for massless legs; accelerations at rest).
#include "stewartlab/plant/closed_chain.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "stewartlab/error.hpp"
#include "stewartlab/nominal/nominal_terms.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

PlantConditions massless_legs() {
  PlantConditions c;
  c.leg_mass_scale.setZero();
  return c;
}

TEST(ClosedChain, AssemblesAtRandomReachablePoses) {
  const ClosedChain chain(default_model(), PlantConditions{});
  std::mt19937_64 rng(50);
  for (int n = 0; n < 30; ++n) {
    const Vec6 q = testing::random_pose(rng, 0.4, 0.25);
    const Vec6 q_dot = testing::random_vec6(rng, 0.5);
    const SimTK::State state = chain.assemble(q, q_dot);
    PlantState read;
    chain.read(state, read);
    EXPECT_LE(read.constraint_error, 1e-10);
    EXPECT_LT((read.q - q).cwiseAbs().maxCoeff(), 1e-10) << "pose " << q.transpose();
    EXPECT_LT((read.q_dot - q_dot).cwiseAbs().maxCoeff(), 1e-10);
    // The velocity constraints hold too.
    EXPECT_LT(SimTK::max(SimTK::abs(state.getUErr())), 1e-10);
  }
}

TEST(ClosedChain, LegsOfFormulationAreThe15EquationCut) {
  const ClosedChain chain(default_model(), PlantConditions{});
  const SimTK::State state = chain.assemble(default_model().home_pose, Vec6::Zero());
  // 6 legs x (2 universal + 1 slider) + 3 for the plate's ball; 5 Ball constraints of 3
  // equations each, plus the normalization of the ball's quaternion.
  EXPECT_EQ(state.getNU(), 21);
  EXPECT_EQ(state.getNQErr(), 5 * 3 + 1);
}

TEST(ClosedChain, RefusesAPoseOutsideTheStroke) {
  const ClosedChain chain(default_model(), PlantConditions{});
  Vec6 q = default_model().home_pose;
  q[2] = 4.6;
  EXPECT_THROW(chain.assemble(q, Vec6::Zero()), KinematicsError);
}

TEST(ClosedChain, StaticForcesWithMasslessLegsAreJinvTG0) {
  const ClosedChain chain(default_model(), massless_legs());
  std::mt19937_64 rng(51);
  for (int n = 0; n < 10; ++n) {
    const Vec6 q = testing::random_pose(rng);
    NominalTerms t;
    nominal_terms(default_model(), q, Vec6::Zero(), t);
    const Vec6 expected = t.J.transpose().partialPivLu().solve(t.G0);
    const Vec6 f = chain.static_forces(q);
    EXPECT_LT((f - expected).norm(), 1e-9 * expected.norm()) << f.transpose() << "\n"
                                                             << expected.transpose();
  }
}

TEST(ClosedChain, StaticForcesHoldTheFullPlantAtRest) {
  const ClosedChain chain(default_model(), PlantConditions{});
  std::mt19937_64 rng(52);
  for (int n = 0; n < 10; ++n) {
    const Vec6 q = testing::random_pose(rng);
    const Vec6 f = chain.static_forces(q);
    SimTK::State state = chain.assemble(q, Vec6::Zero());
    chain.set_actuator_forces(state, f);
    EXPECT_LT(chain.task_acceleration(state).cwiseAbs().maxCoeff(), 1e-8);
    // Without the forces it falls: the check above is not vacuous.
    chain.set_actuator_forces(state, Vec6::Zero());
    EXPECT_GT(chain.task_acceleration(state).cwiseAbs().maxCoeff(), 1.0);
  }
  // The legs carry weight too: more than the plate's 3137.5 N per leg at home.
  const Vec6 home = chain.static_forces(default_model().home_pose);
  EXPECT_GT(home.minCoeff(), 3137.5 + 100.0);
}

TEST(ClosedChain, MasslessLegTaskInertiaIsM0) {
  const ClosedChain chain(default_model(), massless_legs());
  std::mt19937_64 rng(53);
  for (int n = 0; n < 10; ++n) {
    const Vec6 q = testing::random_pose(rng);
    NominalTerms t;
    nominal_terms(default_model(), q, Vec6::Zero(), t);
    EXPECT_LT((chain.task_inertia(q) - t.M0).norm(), 1e-9 * t.M0.norm());
  }
}

TEST(ClosedChain, LegsAddInertiaSeenInTaskSpace) {
  const ClosedChain chain(default_model(), PlantConditions{});
  const Vec6 q = default_model().home_pose;
  NominalTerms t;
  nominal_terms(default_model(), q, Vec6::Zero(), t);
  const Mat6 M = chain.task_inertia(q);
  EXPECT_LT((M - M.transpose()).norm(), 1e-9 * M.norm());
  // M - M0 is the legs' share: positive semi-definite and not zero.
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(M - t.M0);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-9 * M.norm());
  EXPECT_GT(eig.eigenvalues().maxCoeff(), 10.0);
}

// Each leg's share of the task inertia is linear in its own mass scale: the shares added one
// leg at a time (scale 1 -> 2 on leg i alone) sum to doubling every leg at once, and a scale on
// one leg changes the inertia (each leg is scaled, not the first one for all).
TEST(ClosedChain, LegMassScaleActsPerLeg) {
  const Vec6 q = default_model().home_pose;
  auto inertia = [&](const Vec6& scale) {
    PlantConditions c;
    c.leg_mass_scale = scale;
    return ClosedChain(default_model(), c).task_inertia(q);
  };
  const Mat6 ones = inertia(Vec6::Ones());
  Mat6 sum = Mat6::Zero();
  for (int i = 0; i < kLegCount; ++i) {
    Vec6 scale = Vec6::Ones();
    scale[i] = 2.0;
    const Mat6 share = inertia(scale) - ones;
    EXPECT_GT(share.norm(), 1e-3 * ones.norm()) << "leg " << i;
    sum += share;
  }
  EXPECT_LT((sum - (inertia(Vec6::Constant(2.0)) - ones)).norm(), 1e-9 * ones.norm());
  Vec6 mixed = Vec6::Ones();
  mixed[3] = 0.0;
  EXPECT_THROW(inertia(mixed), InputError);  // massless and massive legs together
}

}  // namespace
}  // namespace stewartlab
