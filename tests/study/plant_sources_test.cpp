// The plant- and sensor-side sources of a study reach the runs as their keys say, each checked
// against the same run set up another way: a drawn friction-estimate scale of 0.5 is the run whose
// controllers are given half their friction_hat; a pose-noise scale of 2 is twice the pose noise;
// a drawn control delay is the plant's. Each is recorded in /trials/params with its unit and
// distribution, and pose noise gives the same numbers from the same seed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/runner/study_runner.hpp"
#include "stewartlab/study/trial_sampler.hpp"

namespace stewartlab {
namespace {

// The plate study of the results tests (two controllers, 0.2 s) with `text` added.
LoadedStudy plate_study_with(const std::string& text) {
  const std::string path = STEWARTLAB_SOURCE_DIR "/tests/data/.test-sources-" +
                           std::to_string(getpid()) + ".toml";
  std::ofstream(path) << "extends = \"plate-study.toml\"\n" << text;
  LoadedStudy study = load_study(path);
  std::filesystem::remove(path);
  return study;
}

// Trial `id`'s runs, every controller.
TrialOutcome run_trial_of(const LoadedStudy& study, std::int64_t id) {
  return run_study_trial(study, study_context(study), id);
}

void expect_same_runs(const TrialOutcome& a, const TrialOutcome& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t c = 0; c < a.runs.size(); ++c) {
    EXPECT_EQ(a.runs[c].result.status, RunStatus::ok) << a.runs[c].result.message;
    EXPECT_EQ(a.runs[c].result.metrics.itse, b.runs[c].result.metrics.itse) << "controller " << c;
    EXPECT_EQ(a.runs[c].result.metrics.rms_force, b.runs[c].result.metrics.rms_force)
        << "controller " << c;
  }
}

bool same_runs(const TrialOutcome& a, const TrialOutcome& b) {
  for (std::size_t c = 0; c < a.runs.size(); ++c) {
    if (a.runs[c].result.metrics.itse != b.runs[c].result.metrics.itse) return false;
  }
  return true;
}

const ParameterInfo* column(const LoadedStudy& study, const std::string& name) {
  static std::vector<ParameterInfo> columns;
  columns = recorded_parameters(study.spec.uncertainty);
  for (const auto& c : columns) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

TEST(PlantSources, AFrictionHatScaleIsTheLawsGivenThatFrictionEstimate) {
  const LoadedStudy scaled = plate_study_with("[uncertainty]\nfriction_hat_scale = 0.5\n");
  const LoadedStudy given = plate_study_with(
      "[controllers.tsmc_prototype]\nfriction_hat = 450.0\n"
      "[controllers.computed_torque]\nfriction_hat = 450.0\n");
  const LoadedStudy nominal = plate_study_with("");
  const TrialOutcome a = run_trial_of(scaled, 3), b = run_trial_of(given, 3);
  expect_same_runs(a, b);
  EXPECT_FALSE(same_runs(a, run_trial_of(nominal, 3)));  // it did change the laws
  const ParameterInfo* p = column(scaled, "friction_hat_scale");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->unit, "1");
  EXPECT_EQ(p->distribution, "fixed(value=0.5)");
}

TEST(PlantSources, APerLegFrictionHatScaleIsDrawnPerLeg) {
  const LoadedStudy study = plate_study_with(
      "[uncertainty]\nfriction_hat_scale = { dist = \"uniform\", low = 0.5, high = 1.5, "
      "shared = false }\n");
  const TrialParams p = sample_trial(study.spec.uncertainty, study.spec.seed, 0, 12);
  const Vec6 scale = trial_law_variation(study.spec, p).friction_hat_scale;
  EXPECT_GT(scale.maxCoeff() - scale.minCoeff(), 0.0);
  EXPECT_GE(scale.minCoeff(), 0.5);
  EXPECT_LE(scale.maxCoeff(), 1.5);
  ASSERT_NE(column(study, "friction_hat_scale_leg6"), nullptr);
}

TEST(PlantSources, APoseNoiseScaleIsThatMuchPoseNoiseAndTheSameSeedGivesTheSameNumbers) {
  const LoadedStudy scaled =
      plate_study_with("[sensor]\npose_noise_std = 1e-4\n[uncertainty]\npose_noise_scale = 2.0\n");
  const LoadedStudy given = plate_study_with("[sensor]\npose_noise_std = 2e-4\n");
  const TrialOutcome a = run_trial_of(scaled, 1);
  expect_same_runs(a, run_trial_of(given, 1));
  expect_same_runs(a, run_trial_of(scaled, 1));  // same seed, same numbers
  EXPECT_FALSE(same_runs(a, run_trial_of(plate_study_with(""), 1)));
  ASSERT_NE(column(scaled, "pose_noise_scale"), nullptr);
}

TEST(PlantSources, ADrawnControlDelayIsThePlantsDelayAndWholePeriods) {
  const LoadedStudy drawn = plate_study_with("[uncertainty]\ncontrol_delay = 2\n");
  const LoadedStudy given = plate_study_with("[plant]\ncontrol_delay = 2\n");
  const TrialOutcome a = run_trial_of(drawn, 0);
  expect_same_runs(a, run_trial_of(given, 0));
  EXPECT_FALSE(same_runs(a, run_trial_of(plate_study_with(""), 0)));

  // [0, 3] draws each of 0, 1, 2, 3 about equally often.
  const LoadedStudy range = plate_study_with("[uncertainty]\ncontrol_delay = [0, 3]\n");
  int counts[4] = {0, 0, 0, 0};
  const int n = 4000;
  for (int id = 0; id < n; ++id) {
    const TrialParams p = sample_trial(range.spec.uncertainty, range.spec.seed, id, n);
    const int d = trial_actuators(range.spec, p).delay;
    ASSERT_GE(d, 0);
    ASSERT_LE(d, 3);
    ++counts[d];
  }
  for (int d = 0; d < 4; ++d) EXPECT_NEAR(counts[d], n / 4, 5 * std::sqrt(n * 0.25 * 0.75)) << d;
  const ParameterInfo* p = column(range, "control_delay");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->unit, "control periods");
  EXPECT_EQ(p->distribution, "uniform(low=-0.5, high=3.5), rounded to the nearest whole number");
}

}  // namespace
}  // namespace stewartlab
