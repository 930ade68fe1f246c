// Trial draws depend on the study seed and the trial id only, are fixed for uniform ranges under
// random sampling (so such studies' files stay reproducible), and reach the plant and sensor as
// named.
#include "stewartlab/study/trial_sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

namespace stewartlab {
namespace {

UncertaintySpec ranges() {
  UncertaintySpec u;
  u[Quantity::friction_coeff].distribution = Distribution::uniform(800.0, 1200.0);
  u[Quantity::payload_mass].distribution = Distribution::uniform(0.0, 200.0);
  u[Quantity::noise_std_scale].distribution = Distribution::uniform(0.5, 2.0);
  u[Quantity::leg_mass_scale].distribution = Distribution::uniform(1.0, 1.0);
  u[Quantity::friction_coeff].shared = true;
  u[Quantity::leg_mass_scale].shared = true;
  return u;
}

TEST(TrialSampler, SameSeedAndIdSameDrawsInEveryDesign) {
  for (SamplingDesign design :
       {SamplingDesign::random, SamplingDesign::latin_hypercube, SamplingDesign::sobol}) {
    UncertaintySpec u = ranges();
    u.sampling = design;
    EXPECT_EQ(sample_trial(u, 5, 17, 40).recorded, sample_trial(u, 5, 17, 40).recorded);
    EXPECT_NE(sample_trial(u, 5, 17, 40).recorded, sample_trial(u, 5, 18, 40).recorded);
  }
}

// The draws of [low, high] ranges under random sampling (the paper's robustness study): a
// std::uniform_real_distribution per range that is not fixed, in the order friction, payload,
// noise, leg mass, from the trial's generator.
TEST(TrialSampler, UniformRangesKeepThePresentDraws) {
  for (int id = 0; id < 200; ++id) {
    std::mt19937_64 rng(trial_seed(5, id) ^ 0x5DEECE66Dull);
    const double friction = std::uniform_real_distribution<double>(800.0, 1200.0)(rng);
    const double payload = std::uniform_real_distribution<double>(0.0, 200.0)(rng);
    const double noise = std::uniform_real_distribution<double>(0.5, 2.0)(rng);
    const TrialParams p = sample_trial(ranges(), 5, id, 200);
    EXPECT_EQ(p.recorded, (std::vector<double>{friction, payload, noise, 1.0}));
    EXPECT_EQ(p[Quantity::friction_coeff], Vec6::Constant(friction));
  }
  EXPECT_NE(trial_seed(5, 1), trial_seed(6, 1));
}

TEST(TrialSampler, LatinHypercubeHitsEveryStratumOnce) {
  const int trials = 64, dims = 5;
  std::vector<std::set<int>> strata(dims);
  for (int id = 0; id < trials; ++id) {
    const auto u =
        unit_point(SamplingDesign::latin_hypercube, 7, trial_seed(7, id), id, trials, dims);
    for (int d = 0; d < dims; ++d) {
      ASSERT_GE(u[d], 0.0);
      ASSERT_LT(u[d], 1.0);
      strata[d].insert(static_cast<int>(u[d] * trials));
    }
  }
  for (int d = 0; d < dims; ++d) EXPECT_EQ(strata[d].size(), static_cast<std::size_t>(trials));
  // Through a distribution: friction in [0, 6400] N has one trial in each 100 N band.
  UncertaintySpec u = ranges();
  u.sampling = SamplingDesign::latin_hypercube;
  u[Quantity::friction_coeff].distribution = Distribution::uniform(0.0, 6400.0);
  std::set<int> bands;
  for (int id = 0; id < trials; ++id) {
    bands.insert(
        static_cast<int>(sample_trial(u, 7, id, trials)[Quantity::friction_coeff][0] / 100.0));
  }
  EXPECT_EQ(bands.size(), static_cast<std::size_t>(trials));
}

TEST(TrialSampler, SobolPointsAreBoostsSequenceWhateverTheTrialOrder) {
  const int dims = 4, trials = 100;
  boost::random::sobol engine(dims);
  std::vector<std::vector<double>> sequence(trials + 1, std::vector<double>(dims));
  for (auto& point : sequence) {
    for (double& x : point) x = std::ldexp(static_cast<double>(engine()), -64);
  }
  std::vector<int> order(trials);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  for (int id : order) {
    // Point 0 is the origin, skipped: trial id takes point id + 1.
    EXPECT_EQ(unit_point(SamplingDesign::sobol, 1, trial_seed(1, id), id, trials, dims),
              sequence[id + 1])
        << id;
  }
}

TEST(TrialSampler, PerLegDrawsAreIndependentSharedOnesEqual) {
  UncertaintySpec u = ranges();
  u[Quantity::friction_coeff].shared = false;
  u[Quantity::viscous_friction] = {true, Distribution::uniform(10.0, 20.0), true};
  const TrialParams p = sample_trial(u, 2, 0, 1);
  const Vec6 f = p[Quantity::friction_coeff];
  EXPECT_GT(f.maxCoeff() - f.minCoeff(), 1.0);
  EXPECT_EQ(p[Quantity::viscous_friction], Vec6::Constant(p[Quantity::viscous_friction][0]));
  // Columns: six friction legs, then payload, noise, leg mass, one viscous.
  const auto columns = recorded_parameters(u);
  ASSERT_EQ(columns.size(), p.recorded.size());
  ASSERT_EQ(columns.size(), 10u);
  EXPECT_EQ(columns[0].name, "friction_coeff_leg1");
  EXPECT_EQ(columns[5].name, "friction_coeff_leg6");
  EXPECT_EQ(columns[9].name, "viscous_friction");
  EXPECT_EQ(columns[9].unit, "N s/m");
  EXPECT_EQ(columns[9].distribution, "uniform(low=10, high=20)");
  for (int leg = 0; leg < 6; ++leg) EXPECT_EQ(p.recorded[leg], f[leg]);
}

TEST(TrialSampler, DrawsReachThePlantTheStartAndTheSensor) {
  StudySpec study;
  study.conditions.disturbance.magnitude.setConstant(15000.0);
  study.conditions.disturbance.start = 2.0;
  study.conditions.disturbance.end = 2.1;
  study.run.start_pose << 0.0, 0.0, 2.0, 0.0, 0.0, 0.0;
  UncertaintySpec& u = study.uncertainty;
  u = ranges();
  u[Quantity::leg_mass_scale] = {true, Distribution::uniform(0.5, 1.5), false};
  u[Quantity::viscous_friction] = {true, Distribution::fixed_at(40.0), false};
  u[Quantity::pulse_start] = {true, Distribution::fixed_at(1.0), false};
  u[Quantity::pulse_duration] = {true, Distribution::fixed_at(0.5), false};
  u[Quantity::start_angle_error] = {true, Distribution::fixed_at(0.01), false};
  u[Quantity::rate_bias_linear] = {true, Distribution::fixed_at(0.002), false};
  const TrialParams p = sample_trial(u, 3, 4, 10);
  const PlantConditions c = trial_conditions(study, p);
  EXPECT_EQ(c.leg_mass_scale, p[Quantity::leg_mass_scale]);
  EXPECT_GT(c.leg_mass_scale.maxCoeff() - c.leg_mass_scale.minCoeff(), 0.01);  // per leg
  EXPECT_EQ(c.friction.viscous, Vec6::Constant(40.0));
  EXPECT_EQ(c.disturbance.magnitude, Vec6::Constant(15000.0));  // not drawn: nominal
  EXPECT_DOUBLE_EQ(c.disturbance.start, 1.0);
  EXPECT_DOUBLE_EQ(c.disturbance.end, 1.5);
  const Vec6 pose = trial_start_pose(study, p);
  EXPECT_DOUBLE_EQ(pose[2], 2.0);
  EXPECT_DOUBLE_EQ(pose[3], 0.01);
  EXPECT_DOUBLE_EQ(pose[5], 0.01);
  const VelocityNoiseSpec noise = trial_noise(study, p);
  EXPECT_DOUBLE_EQ(noise.rate_bias[0], 0.002);
  EXPECT_DOUBLE_EQ(noise.rate_bias[3], 0.0);
}

}  // namespace
}  // namespace stewartlab
