// The paper's qualitative result on the Simbody plant (studies/paper.toml): the TSMC prototype's
// ITSE is below the robust nonlinear law's on every axis. The numbers themselves differ from
// Table 1 (README, "The paper study").
#include <gtest/gtest.h>

#include "stewartlab/runner/study_runner.hpp"
#include "support/sanitized.hpp"

namespace stewartlab {
namespace {

TEST(PaperStudy, TsmcPrototypeBeatsRobustNonlinearOnEveryAxis) {
  STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS();
  StudyOverrides o;
  o.controllers = {"tsmc_prototype", "robust_nonlinear"};
  const LoadedStudy study = load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml", o);
  const TrialOutcome t = run_study_trial(study, study_context(study), 0);
  ASSERT_EQ(study.spec.controllers[0].name, "tsmc_prototype");  // the order asked for
  ASSERT_EQ(t.runs[0].result.status, RunStatus::ok) << t.runs[0].result.message;
  ASSERT_EQ(t.runs[1].result.status, RunStatus::ok) << t.runs[1].result.message;
  const Vec6 tsmc = t.runs[0].result.metrics.itse, rn = t.runs[1].result.metrics.itse;
  std::cout << "ITSE tsmc_prototype:   " << tsmc.transpose() << "\n"
            << "ITSE robust_nonlinear: " << rn.transpose() << "\n";
  for (int i = 0; i < 6; ++i) EXPECT_LT(tsmc[i], rn[i]) << "axis " << i;
  // Both settle after the pulse: the comparison is between working controllers.
  EXPECT_LT(t.runs[0].result.metrics.max_abs_error_final.maxCoeff(), 1e-3);
  EXPECT_LT(t.runs[1].result.metrics.max_abs_error_final.maxCoeff(), 0.05);
}

}  // namespace
}  // namespace stewartlab
