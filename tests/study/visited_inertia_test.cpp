// Property 1 over the poses the paper study visits: the range is the reference's closed-form
// extremes plus the start pose and margin; the full plant's inertia bounds lie above M0's (the
// legs only add kinetic energy); both are printed for the README.
#include "stewartlab/study/visited_inertia.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "stewartlab/parsers/study_file.hpp"

namespace stewartlab {
namespace {

TEST(VisitedInertia, RangeIsTheSinusoidsExtremesAndTheStartPlusTheMargin) {
  const LoadedStudy s = load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml");
  const auto& ref = dynamic_cast<const SinusoidTrajectory&>(*s.spec.trajectory);
  const PoseRange r = visited_poses(s.spec, Vec6::Constant(0.01));
  for (int i = 0; i < 6; ++i) {
    // 5 s at 3 rad/s passes every extreme of the sine; the 1 ms samples come within 5e-6.
    const double low =
        std::min(ref.offset[i] - std::abs(ref.amplitude[i]), s.spec.run.start_pose[i]);
    const double high =
        std::max(ref.offset[i] + std::abs(ref.amplitude[i]), s.spec.run.start_pose[i]);
    EXPECT_NEAR(r.low[i], low - 0.01, 5e-6) << i;
    EXPECT_NEAR(r.high[i], high + 0.01, 5e-6) << i;
  }
}

TEST(VisitedInertia, FullPlantBoundsLieAboveM0sOverThePaperStudysPoses) {
  const LoadedStudy s = load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml");
  const PoseRange r = visited_poses(s.spec);
  const InertiaBounds m0 = nominal_inertia_bounds(s.model, r);
  const InertiaBounds full = full_inertia_bounds(s.model, s.spec, r);
  std::cout << "Property 1 over the paper study's poses +- 0.05: M0 " << m0.m_low << " .. "
            << m0.m_high << " (" << m0.poses << " poses), full plant " << full.m_low << " .. "
            << full.m_high << " (" << full.poses << " poses)\n";
  ASSERT_GT(m0.poses, 10000);
  ASSERT_GT(full.poses, 40);
  // Home is inside the range: M0 there is diag(m, m, m, Ix, Iy, Iz).
  EXPECT_LT(m0.m_low, 304.485);
  EXPECT_GE(m0.m_high, 1216.93 * (1 - 1e-12));
  // The range is narrower than Property 1's default box (home +- 0.5 m, 0.3 rad): 242.65 there.
  EXPECT_GT(m0.m_low, 242.65);
  EXPECT_GE(full.m_low, m0.m_low);
  EXPECT_GT(full.m_high, 1.1 * m0.m_high);  // the legs add about a fifth in translation
}

}  // namespace
}  // namespace stewartlab
