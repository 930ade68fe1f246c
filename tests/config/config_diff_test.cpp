// Naming the keys two resolved configurations differ in, for a refused --resume.
#include "stewartlab/config/config_diff.hpp"

#include <gtest/gtest.h>

namespace stewartlab {
namespace {

const char* kStored = R"(
[study]
name = "paper"
trials = 4
[study.run]
duration = 5.0
settling_band = [0.001, 0.001]
[platform_model.plate]
mass = 1216.93
)";

TEST(ConfigDiff, NamesChangedAddedAndRemovedKeys) {
  const char* wanted = R"(
[study]
name = "paper"
trials = 4
seed = 3
[study.run]
duration = 6.0
settling_band = [0.001, 0.002]
[platform_model.plate]
)";
  const auto keys = config_differences(kStored, wanted);
  EXPECT_EQ(keys, (std::vector<std::string>{"platform_model.plate.mass", "study.run.duration",
                                            "study.run.settling_band", "study.seed"}));
}

TEST(ConfigDiff, EqualConfigurationsHaveNoDifferences) {
  EXPECT_TRUE(config_differences(kStored, kStored).empty());
}

TEST(ConfigDiff, RefusalSuggestsOverwriteOnlyWhenNoTrialIsLost) {
  const char* wanted = "[study]\nname = \"paper\"\ntrials = 5\n";
  const std::string empty =
      resume_refusal("r.h5", kStored, wanted, 0, OptionSpelling::command_line);
  EXPECT_NE(empty.find("study.trials"), std::string::npos) << empty;
  EXPECT_NE(empty.find("--overwrite to start again"), std::string::npos) << empty;
  const std::string held = resume_refusal("r.h5", kStored, wanted, 3, OptionSpelling::command_line);
  EXPECT_EQ(held.find("use --overwrite"), std::string::npos) << held;
  EXPECT_NE(held.find("delete the 3 trial(s)"), std::string::npos) << held;
  // From Python, run_study's keywords.
  const std::string python = resume_refusal("r.h5", kStored, wanted, 3, OptionSpelling::python);
  EXPECT_NE(python.find("resume=True needs the same study"), std::string::npos) << python;
  EXPECT_NE(python.find("another out (overwrite=True would delete"), std::string::npos) << python;
  EXPECT_EQ(python.find("--"), std::string::npos) << python;
}

}  // namespace
}  // namespace stewartlab
