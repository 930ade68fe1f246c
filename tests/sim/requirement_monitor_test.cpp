// Requirement margins (STL quantitative semantics) on signals whose worst instants are known,
// against values computed by hand: a pass, a fail and the boundary of each form. Times step by
// 1/8 s and errors are multiples of 2^-n mm, so every value below is exact in binary.
#include "stewartlab/sim/requirement_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

namespace stewartlab {
namespace {

constexpr double kDt = 0.125;  // s
constexpr double kEnd = 4.0;   // s

RequirementSpec on_error(std::vector<int> axes, double bound, double from, double to) {
  RequirementSpec r;
  r.name = "r";
  r.channels = std::move(axes);
  r.bound.setConstant(bound);
  r.from = from;
  r.to = to;
  r.units = "m";
  return r;
}

RequirementSpec recovery(int axis, double bound, double within) {
  RequirementSpec r = on_error({axis}, bound, 0.0, 0.0);
  r.form = RequirementForm::eventually_always;
  r.within = within;
  return r;
}

// The margins of `specs` over a run of e(t) and forces f(t), sampled every kDt from 0 to kEnd.
std::vector<double> margins(const std::vector<RequirementSpec>& specs,
                            const std::function<Vec6(double)>& e,
                            const std::function<Vec6(double)>& f = {}, double pulse_end = 1.0) {
  RequirementMonitor monitor(specs, pulse_end);
  for (int k = 0; k * kDt <= kEnd; ++k) {
    const double t = k * kDt;
    const Vec6 force = f ? f(t) : Vec6::Zero();
    monitor.add(t, e(t), force, 2.0 * force);
  }
  return monitor.finish(true);
}

// e_X = 0.5 mm/s * t, e_Y = -0.25 mm/s * t: over [1, 2] the worst instant is t = 2, with
// |e_X| = 1 mm, |e_Y| = 0.5 mm; outside it e_X grows to 2 mm, which the interval ignores.
Vec6 ramp(double t) {
  Vec6 e = Vec6::Zero();
  e[0] = 0.5e-3 * t;
  e[1] = -0.25e-3 * t;
  return e;
}

TEST(RequirementMonitor, AlwaysOverAnIntervalIsTheWorstInstantsRoom) {
  const auto m = margins({on_error({0, 1}, 2e-3, 1.0, 2.0),     // pass: 2 - 1 mm
                          on_error({0, 1}, 1e-3, 1.0, 2.0),     // boundary: 1 - 1 mm
                          on_error({0, 1}, 0.75e-3, 1.0, 2.0),  // fail: 0.75 - 1 mm
                          on_error({1}, 0.75e-3, 1.0, 2.0),     // Y alone: 0.75 - 0.5 mm
                          on_error({0}, 1e-3, 0.0, kEnd)},      // the whole run: 1 - 2 mm
                         ramp);
  ASSERT_EQ(m.size(), 5u);
  EXPECT_EQ(m[0], 1e-3);
  EXPECT_EQ(m[1], 0.0);  // met, on the boundary (|e| <= bound)
  EXPECT_EQ(m[2], -0.25e-3);
  EXPECT_EQ(m[3], 0.25e-3);
  EXPECT_EQ(m[4], -1e-3);
}

// e_Z: 4 mm until the pulse ends at t = 1, then back linearly to 0 at t = 2 (4 mm per s), so
// the room to a 1 mm bound, 1 mm - |e_Z|, rises to 0 at t = 1.75 and stays >= 0 afterwards.
Vec6 recovering(double t) {
  Vec6 e = Vec6::Zero();
  e[2] = t < 1.0 ? 4e-3 : std::max(0.0, 4e-3 * (2.0 - t));
  return e;
}

TEST(RequirementMonitor, RecoveryIsTheBestRestartInTheWindow) {
  // The best t' in [1, 1 + within] is its end (the room rises): 1 mm - |e_Z(1 + within)|.
  const auto m = margins({recovery(2, 1e-3, 1.0),   // t' = 2: 1 - 0 mm: pass
                          recovery(2, 1e-3, 0.75),  // t' = 1.75: 1 - 1 mm: the boundary
                          recovery(2, 1e-3, 0.5)},  // t' = 1.5: 1 - 2 mm: fail
                         recovering);
  EXPECT_EQ(m[0], 1e-3);
  EXPECT_EQ(m[1], 0.0);
  EXPECT_EQ(m[2], -1e-3);
}

TEST(RequirementMonitor, RecoveryMustLastToTheEnd) {
  // A 1.5 mm excursion at t = 3, after the window: every restart sees it, 1 - 1.5 mm.
  const auto m = margins({recovery(2, 1e-3, 1.0)}, [](double t) {
    Vec6 e = recovering(t);
    if (t == 3.0) e[2] = -1.5e-3;
    return e;
  });
  EXPECT_EQ(m[0], -0.5e-3);
}

TEST(RequirementMonitor, ForceBoundsEveryLegAtAllTimes) {
  auto forces = [](double t) {
    Vec6 f = Vec6::Constant(-1000.0);
    if (t == 2.5) f[3] = -31000.0;  // leg 4 at one instant
    return f;
  };
  RequirementSpec held = on_error({0, 1, 2, 3, 4, 5}, 30000.0, 0.0, kEnd);
  held.signal = RequirementSignal::force;
  RequirementSpec commanded = held;  // the monitor's command is twice the held force here
  commanded.signal = RequirementSignal::force_command;
  commanded.bound.setConstant(62000.0);
  const auto m = margins(
      {held, commanded}, [](double) { return Vec6::Zero(); }, forces);
  EXPECT_EQ(m[0], -1000.0);
  EXPECT_EQ(m[1], 0.0);
}

TEST(RequirementMonitor, ARunCutShortMeetsNoRequirement) {
  RequirementMonitor monitor({on_error({0}, 1.0, 0.0, 1.0), recovery(0, 1.0, 1.0)}, 1.0);
  monitor.add(0.0, Vec6::Zero(), Vec6::Zero(), Vec6::Zero());
  for (double m : monitor.finish(false)) EXPECT_EQ(m, -std::numeric_limits<double>::infinity());
}

TEST(RequirementMonitor, ARecoveryWindowAfterTheRunIsViolated) {
  const auto m = margins({recovery(0, 1.0, 0.5)}, ramp, {}, kEnd + 1.0);
  EXPECT_EQ(m[0], -std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace stewartlab
