// Trajectories: derivatives against central differences of the positions; the point-to-point
// move's end conditions.
#include "stewartlab/sim/trajectory.hpp"

#include <gtest/gtest.h>

namespace stewartlab {
namespace {

void expect_consistent_derivatives(const Trajectory& traj, double t) {
  const double h = 1e-5;
  const Vec6 v = (traj.at(t + h).q - traj.at(t - h).q) / (2 * h);
  const Vec6 a = (traj.at(t + h).q_dot - traj.at(t - h).q_dot) / (2 * h);
  EXPECT_LT((traj.at(t).q_dot - v).cwiseAbs().maxCoeff(), 1e-7) << "t = " << t;
  EXPECT_LT((traj.at(t).q_ddot - a).cwiseAbs().maxCoeff(), 1e-6) << "t = " << t;
}

TEST(Trajectory, SinusoidDerivatives) {
  SinusoidTrajectory s;
  s.offset << 0, 0, 2, 0, 0, 0;
  s.amplitude << 0.25, 0.25, 0.1, -0.1, 0.1, 0.1;
  s.frequency << 3, 3, 3, 2, 1, 4;
  s.phase << 0, 1.57, 0, 0.3, 0, 0;
  for (double t : {0.0, 0.37, 1.2, 4.9}) expect_consistent_derivatives(s, t);
  EXPECT_NEAR(s.at(0.0).q[1], 0.25 * std::sin(1.57), 1e-15);
}

TEST(Trajectory, PointToPointIsSmoothAndEndsAtRest) {
  PointToPointTrajectory p;
  p.start << 0, 0, 2, 0, 0, 0;
  p.goal << 0.2, -0.1, 2.3, 0.1, 0, -0.1;
  p.t0 = 0.5;
  p.t1 = 2.0;
  for (double t : {0.6, 1.0, 1.25, 1.9}) expect_consistent_derivatives(p, t);
  EXPECT_EQ(p.at(0.0).q, p.start);
  EXPECT_EQ(p.at(3.0).q, p.goal);
  EXPECT_LT((p.at(1.25).q - 0.5 * (p.start + p.goal)).norm(), 1e-15);  // symmetric blend
  for (double t : {0.5, 2.0}) {
    EXPECT_LT(p.at(t).q_dot.norm(), 1e-12);
    EXPECT_LT(p.at(t).q_ddot.norm(), 1e-12);
  }
}

}  // namespace
}  // namespace stewartlab
