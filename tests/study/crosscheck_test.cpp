// A study on the task-space plant checks itself against Simbody: the checked trials' runs are
// repeated on Simbody and their largest discrepancies stored; the others store NaN.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "stewartlab/plant/task_space_plant.hpp"
#include "stewartlab/results/results_file.hpp"
#include "stewartlab/runner/study_runner.hpp"
#include "stewartlab/study/crosscheck.hpp"
#include "support/sanitized.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

// Three short trials on the fast plant (of one law unless told).
LoadedStudy fast_study(std::vector<std::string> controllers = {"computed_torque"}) {
  StudyOverrides o;
  o.trials = 3;
  o.timeseries = 0;
  o.duration = 0.2;
  o.plant = "task_space";
  o.controllers = std::move(controllers);
  return load_study(STEWARTLAB_SOURCE_DIR "/tests/data/short-study.toml", o);
}

ResultsSummary run_and_read(const LoadedStudy& study, const char* name) {
  StudyOptions options;
  options.out =
      (std::filesystem::temp_directory_path() /
       (std::string("stewartlab-crosscheck-") + name + "-" + std::to_string(getpid()) + ".h5"))
          .string();
  options.threads = 2;
  run_study(study, options);
  const ResultsSummary s = read_results_summary(options.out);
  std::filesystem::remove(options.out);
  return s;
}

TEST(Crosscheck, CheckedRunsStoreTheirDiscrepancyFromATightSimbodyRunOthersNaN) {
  LoadedStudy study = fast_study();
  study.spec.crosscheck.every = 2;  // trials 0 and 2
  // A tight reference: the two plants then agree to well below 1e-8 m (the plant tests show
  // 1e-10 m), so a comparison of the wrong samples or the wrong signals would show.
  study.spec.integrator.kind = IntegratorKind::runge_kutta_merson;
  study.spec.integrator.fixed_step = 0.0;
  study.spec.integrator.accuracy = 1e-10;
  study.spec.integrator.constraint_tolerance = 1e-12;
  const ResultsSummary s = run_and_read(study, "tight");
  ASSERT_EQ(s.trial_ids.size(), 3u);
  const auto& c = s.controllers.front();
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec6& pose = c.crosscheck_pose_error[k];
    const Vec6& force = c.crosscheck_force_error[k];
    if (s.trial_ids[k] % 2 == 0) {
      EXPECT_TRUE(pose.allFinite() && force.allFinite()) << pose.transpose();
      EXPECT_LT(pose.maxCoeff(), 1e-8) << pose.transpose();
      EXPECT_GE(pose.minCoeff(), 0.0);
      EXPECT_LT(force.maxCoeff(), 1.0) << force.transpose();  // N, of forces near 1e4 N
    } else {
      EXPECT_TRUE(pose.array().isNaN().all()) << pose.transpose();
      EXPECT_TRUE(force.array().isNaN().all()) << force.transpose();
    }
  }
}

TEST(Crosscheck, ACheckedTrialRepeatsOneRunTheControllersInTurn) {
  LoadedStudy study = fast_study({"computed_torque", "tsmc_prototype"});
  study.spec.crosscheck.every = 1;  // trial 0: the first law, 1: the second, 2: the first
  const ResultsSummary s = run_and_read(study, "turns");
  ASSERT_EQ(s.trial_ids.size(), 3u);
  ASSERT_EQ(s.controllers.size(), 2u);
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t c = 0; c < 2; ++c) {
      const Vec6& pose = s.controllers[c].crosscheck_pose_error[k];
      const bool checked = static_cast<std::size_t>(s.trial_ids[k] % 2) == c;
      EXPECT_EQ(pose.allFinite(), checked) << "trial " << s.trial_ids[k] << ", controller " << c;
      EXPECT_EQ(pose.array().isNaN().all(), !checked)
          << "trial " << s.trial_ids[k] << ", controller " << c;
    }
  }
}

TEST(Crosscheck, EveryZeroChecksNothing) {
  LoadedStudy study = fast_study();
  study.spec.crosscheck.every = 0;
  const ResultsSummary s = run_and_read(study, "off");
  for (const auto& row : s.controllers.front().crosscheck_pose_error) {
    EXPECT_TRUE(row.array().isNaN().all()) << row.transpose();
  }
}

TEST(Crosscheck, OnlyTheTaskSpacePlantIsChecked) {
  LoadedStudy study = fast_study();
  study.spec.plant = PlantKind::simbody;  // the reference itself
  study.spec.crosscheck.every = 1;
  const ResultsSummary s = run_and_read(study, "simbody");
  for (const auto& row : s.controllers.front().crosscheck_pose_error) {
    EXPECT_TRUE(row.array().isNaN().all()) << row.transpose();
  }
}

// The check can fail: a fast plant with a known error is reported, the real one is not. The
// error: the upper legs' transverse inertia off by kInertiaError in the task-space plant alone,
// which moves the pose of the paper's TSMC prototype run by more than 1e-5 m from a tight
// Simbody run over its start (measured here, independently of the check: 9.4e-6 m at 10 %).
TEST(Crosscheck, AFastPlantErrorOf1e5MIsReportedAndTheRealPlantPasses) {
  constexpr double kInertiaError = 0.15;
  StudyOverrides o;
  o.controllers = {"tsmc_prototype"};
  o.duration = 1.0;  // s: the start transient and the law's first switching
  o.plant = "task_space";
  LoadedStudy study = load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml", o);
  study.spec.crosscheck.every = 1;
  const StudyContext context = study_context(study);
  const TrialOutcome trial = prepare_trial(study.spec, 0);
  PlatformModel wrong = study.model;
  wrong.upper_leg.inertia_transverse *= 1.0 + kInertiaError;
  const TaskSpacePlantMaker injected = [&wrong](const PlatformModel&, const PlantConditions& c) {
    return std::unique_ptr<Plant>(new TaskSpacePlant(wrong, c));
  };
  const ControllerRun real = run_controller(study, context, trial, 0);
  const ControllerRun off = run_controller(study, context, trial, 0, nullptr, &injected);
  LoadedStudy tight = study;
  tight.spec.plant = PlantKind::simbody;
  tight.spec.integrator = testing::tight_integrator();
  const RunResult reference = run_controller(tight, context, trial, 0).result;
  ASSERT_EQ(reference.status, RunStatus::ok) << reference.message;
  const Vec6 injected_error = compare_runs(off.result.log, reference.log).pose;
  const Vec6 real_error = compare_runs(real.result.log, reference.log).pose;
  std::cout << "against the tight run: real " << real_error.maxCoeff() << ", injected "
            << injected_error.maxCoeff() << "; the check: real "
            << real.crosscheck.pose.maxCoeff() << ", injected "
            << off.crosscheck.pose.maxCoeff() << " (m, rad; tolerance "
            << CrosscheckSpec{}.tolerance << ")\n";
  EXPECT_GE(injected_error.maxCoeff(), 1e-5) << "the injection is smaller than the error to catch";
  EXPECT_LT(real_error.maxCoeff(), 1e-7);
  EXPECT_TRUE(crosscheck_exceeds(off.crosscheck.pose, CrosscheckSpec{}.tolerance))
      << off.crosscheck.pose.transpose();
  EXPECT_FALSE(crosscheck_exceeds(real.crosscheck.pose, CrosscheckSpec{}.tolerance))
      << real.crosscheck.pose.transpose();
}

// Nor does it report a correct fast plant on the hardest runs of the robustness study found
// (docs/validation/simbody-accuracy.md): trial 10 of the computed-torque law and trial 500 of the
// robust nonlinear law, where Simbody at accuracy 1e-5 (the default before) leaves the tight run
// by 5.2e-5 m and 6.5e-6 rad after 3.3 s and 2.8 s, and the check at the 5e-6 tolerance
// reported the fast plant, itself within 3e-8 of the tight run.
TEST(Crosscheck, TheRobustnessStudysHardestRunsFoundPassTheCheck) {
  STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS();
  struct HardRun {
    const char* law;
    std::int64_t trial;
    double duration;  // s: just past where the default before departed
  };
  for (const HardRun& hard :
       {HardRun{"computed_torque", 10, 3.5}, HardRun{"robust_nonlinear", 500, 3.0}}) {
    StudyOverrides o;
    o.controllers = {hard.law};
    o.trials = hard.trial + 1;
    o.timeseries = -1;  // the logs, for the comparisons below
    o.duration = hard.duration;
    o.plant = "task_space";
    LoadedStudy study = load_study(STEWARTLAB_SOURCE_DIR "/studies/robustness.toml", o);
    study.spec.crosscheck.every = 1;
    const StudyContext context = study_context(study);
    const TrialOutcome trial = prepare_trial(study.spec, hard.trial);
    const ControllerRun checked = run_controller(study, context, trial, 0);
    LoadedStudy tight = study;
    tight.spec.plant = PlantKind::simbody;
    tight.spec.integrator = testing::tight_integrator();
    const RunResult reference = run_controller(tight, context, trial, 0).result;
    LoadedStudy before = tight;
    before.spec.integrator = IntegratorSpec{};
    before.spec.integrator.accuracy = 1e-5;
    const RunResult old = run_controller(before, context, trial, 0).result;
    ASSERT_EQ(reference.status, RunStatus::ok) << hard.law << ": " << reference.message;
    ASSERT_EQ(old.status, RunStatus::ok) << hard.law << ": " << old.message;
    const double fast_error = compare_runs(checked.result.log, reference.log).pose.maxCoeff();
    const double old_error = compare_runs(old.log, reference.log).pose.maxCoeff();
    std::cout << hard.law << ", trial " << hard.trial << ": the check "
              << checked.crosscheck.pose.maxCoeff() << "; against the tight run: the fast plant "
              << fast_error << ", Simbody at accuracy 1e-5 " << old_error << " (m, rad)\n";
    EXPECT_LT(fast_error, 1e-7) << hard.law;
    EXPECT_FALSE(crosscheck_exceeds(checked.crosscheck.pose, CrosscheckSpec{}.tolerance))
        << hard.law << ": " << checked.crosscheck.pose.transpose();
    EXPECT_GT(old_error, CrosscheckSpec{}.tolerance)
        << hard.law << ": the run no longer shows the error of the default before";
  }
}

}  // namespace
}  // namespace stewartlab
