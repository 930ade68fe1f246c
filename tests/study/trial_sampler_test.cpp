// Trial draws depend on the study seed and the trial id only, stay in their ranges, and differ
// between trials.
#include "stewartlab/study/trial_sampler.hpp"

#include <gtest/gtest.h>

#include <set>

namespace stewartlab {
namespace {

UncertaintySpec ranges() {
  UncertaintySpec u;
  u.friction_coeff = {800.0, 1200.0};
  u.payload_mass = {0.0, 200.0};
  u.noise_std_scale = {0.5, 2.0};
  u.leg_mass_scale = {1.0, 1.0};
  return u;
}

TEST(TrialSampler, SameSeedAndIdSameDraws) {
  const TrialParams a = sample_trial(ranges(), trial_seed(5, 17));
  const TrialParams b = sample_trial(ranges(), trial_seed(5, 17));
  EXPECT_EQ(a.friction_coeff, b.friction_coeff);
  EXPECT_EQ(a.payload_mass, b.payload_mass);
  EXPECT_EQ(a.noise_std_scale, b.noise_std_scale);
}

TEST(TrialSampler, DrawsStayInRangeAndDiffer) {
  std::set<double> seen;
  for (int id = 0; id < 500; ++id) {
    const TrialParams p = sample_trial(ranges(), trial_seed(5, id));
    EXPECT_GE(p.friction_coeff, 800.0);
    EXPECT_LE(p.friction_coeff, 1200.0);
    EXPECT_GE(p.payload_mass, 0.0);
    EXPECT_LE(p.payload_mass, 200.0);
    EXPECT_EQ(p.leg_mass_scale, 1.0);  // a fixed range is fixed
    seen.insert(p.friction_coeff);
  }
  EXPECT_EQ(seen.size(), 500u);
  EXPECT_NE(trial_seed(5, 1), trial_seed(6, 1));
}

}  // namespace
}  // namespace stewartlab
