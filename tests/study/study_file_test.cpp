// Study files: the paper study loads with the paper's values, the resolved configuration holds
// the defaults, and bad files give errors naming the key.
#include "stewartlab/io/study_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "stewartlab/error.hpp"
#include "stewartlab/study/study_runner.hpp"

namespace stewartlab {
namespace {

const std::string kPaper = STEWARTLAB_SOURCE_DIR "/studies/paper.toml";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(StudyFile, PaperStudyHasThePapersSetUp) {
  const LoadedStudy s = load_study(kPaper);
  EXPECT_EQ(s.spec.name, "paper");
  EXPECT_DOUBLE_EQ(s.spec.trial.duration, 5.0);
  EXPECT_DOUBLE_EQ(s.spec.conditions.friction.coulomb[3], 1000.0);
  EXPECT_DOUBLE_EQ(s.spec.conditions.disturbance.magnitude[0], 15000.0);
  EXPECT_DOUBLE_EQ(s.spec.conditions.disturbance.start, 2.0);
  EXPECT_DOUBLE_EQ(s.spec.conditions.disturbance.end, 2.1);
  bool found = false;
  for (const auto& c : s.spec.controllers) {
    if (const auto* p = std::get_if<TsmcPrototypeParams>(&c.params)) {
      found = true;
      EXPECT_DOUBLE_EQ(p->tsm.alpha, 0.6);
      EXPECT_DOUBLE_EQ(p->tsm.beta, 0.6);
      EXPECT_DOUBLE_EQ(p->tsm.K1[0], 5000.0);
      EXPECT_DOUBLE_EQ(p->tsm.K2[5], 5000.0);
      EXPECT_DOUBLE_EQ(p->robust.epsilon, 0.01);
      EXPECT_DOUBLE_EQ(p->friction_hat[2], 900.0);
    }
    if (const auto* p = std::get_if<RobustNonlinearParams>(&c.params)) {
      EXPECT_DOUBLE_EQ(p->K[0], 10000.0);
    }
  }
  EXPECT_TRUE(found);
  // The resolved configuration carries values the file left to defaults.
  EXPECT_NE(s.spec.resolved_config.find("constraint_tolerance"), std::string::npos);
  EXPECT_NE(s.spec.resolved_config.find("[platform_model"), std::string::npos);
}

TEST(StudyFile, OverridesReplaceTheFilesValues) {
  StudyOverrides o;
  o.trials = 3;
  o.seed = 99;
  o.duration = 1.5;
  o.controllers = {"ctsmc"};
  const LoadedStudy s = load_study(kPaper, o);
  EXPECT_EQ(s.spec.trials, 3);
  EXPECT_EQ(s.spec.seed, 99u);
  EXPECT_DOUBLE_EQ(s.spec.trial.duration, 1.5);
  ASSERT_EQ(s.spec.controllers.size(), 1u);
  EXPECT_STREQ(s.spec.controllers[0].law(), "ctsmc");
}

TEST(StudyFile, ExtendsMergesTablesAndReplacesControllers) {
  const LoadedStudy paper = load_study(kPaper);
  const LoadedStudy robust = load_study(STEWARTLAB_SOURCE_DIR "/studies/robustness.toml");
  EXPECT_EQ(robust.spec.name, "robustness");
  EXPECT_EQ(robust.spec.trials, 200);
  // Inherited: the paper's disturbance, trajectory start and all its controllers.
  EXPECT_DOUBLE_EQ(robust.spec.conditions.disturbance.magnitude[4], 15000.0);
  EXPECT_EQ(robust.spec.controllers.size(), paper.spec.controllers.size());
  // Its own: the ranges, merged into the plant's payload table key by key.
  EXPECT_DOUBLE_EQ(robust.spec.uncertainty.friction_coeff.low, 500.0);
  EXPECT_DOUBLE_EQ(robust.spec.uncertainty.leg_mass_scale.high, 1.3);
  EXPECT_DOUBLE_EQ(robust.spec.conditions.payload.com_offset.z(), 0.1);
  EXPECT_DOUBLE_EQ(robust.spec.conditions.friction.coulomb[0], 1000.0);

  const LoadedStudy rho = load_study(STEWARTLAB_SOURCE_DIR "/studies/paper-rho.toml");
  ASSERT_EQ(rho.spec.controllers.size(), 8u);  // its own laws only
  for (const auto& c : rho.spec.controllers) {
    EXPECT_TRUE(std::holds_alternative<TsmcPrototypeParams>(c.params) ||
                std::holds_alternative<RobustNonlinearParams>(c.params))
        << c.name;
  }
}

TEST(StudyFile, TrialCountsPast32BitsAreKept) {
  StudyOverrides o;
  o.trials = 4294967297;      // 2^32 + 1
  o.timeseries = 4294967296;  // 2^32
  const LoadedStudy s = load_study(kPaper, o);
  EXPECT_EQ(s.spec.trials, 4294967297);
  EXPECT_EQ(s.spec.timeseries, 4294967296);
  EXPECT_TRUE(prepare_trial(s.spec, 5).keep_timeseries);
  EXPECT_NE(s.spec.resolved_config.find("trials = 4294967297"), std::string::npos);
}

TEST(StudyFile, MoreTrialsThanTheMemoryHoldsAreRefusedNamingTrials) {
  StudyOverrides o;
  o.trials = std::int64_t{1} << 40;
  const LoadedStudy s = load_study(kPaper, o);
  EXPECT_GT(max_trials_in_memory(s.spec.controllers.size()), 1000);
  try {
    check_trials_fit(s.spec);
    FAIL() << "2^40 trials accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("key 'trials'"), std::string::npos) << err.what();
  }
}

TEST(StudyFile, ResolvedConfigurationDoesNotDependOnTheWorkingDirectory) {
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(STEWARTLAB_SOURCE_DIR);
  const std::string from_top = load_study("studies/paper.toml").spec.resolved_config;
  std::filesystem::current_path(STEWARTLAB_SOURCE_DIR "/studies");
  const std::string from_studies = load_study("paper.toml").spec.resolved_config;
  std::filesystem::current_path(cwd);
  EXPECT_EQ(from_top, from_studies);
}

TEST(StudyFile, ADirectoryIsNotAStudyFile) {
  try {
    load_study(STEWARTLAB_SOURCE_DIR "/studies");
    FAIL() << "a directory loaded";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("is a directory"), std::string::npos) << err.what();
  }
}

struct BadStudy {
  const char* name;
  const char* from;
  const char* to;
  const char* message;
};

void PrintTo(const BadStudy& c, std::ostream* os) { *os << c.name; }

class BadStudyFile : public ::testing::TestWithParam<BadStudy> {};

TEST_P(BadStudyFile, ErrorNamesTheKey) {
  std::string text = read(kPaper);
  const auto at = text.find(GetParam().from);
  ASSERT_NE(at, std::string::npos) << GetParam().from;
  text.replace(at, std::string(GetParam().from).size(), GetParam().to);
  // Written beside the original, so that its relative model path still resolves.
  const std::string path = STEWARTLAB_SOURCE_DIR "/studies/.test-" + std::string(GetParam().name) +
                           "-" + std::to_string(getpid()) + ".toml";
  std::ofstream(path) << text;
  std::string message;
  try {
    load_study(path);
  } catch (const InputError& err) {
    message = err.what();
  }
  std::filesystem::remove(path);
  ASSERT_FALSE(message.empty()) << "loaded without error";
  EXPECT_NE(message.find(GetParam().message), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    StudyFile, BadStudyFile,
    ::testing::Values(
        BadStudy{"UnknownKey", "duration = 5.0", "duration = 5.0\ndurration = 5.0",
                 "unknown key 'run.durration'"},
        BadStudy{"WrongType", "duration = 5.0", "duration = \"long\"",
                 "'run.duration': must be a number"},
        BadStudy{"NegativeDuration", "duration = 5.0", "duration = -1.0",
                 "'run.duration': must be a positive number"},
        BadStudy{"AlphaOutOfRange", "alpha = 0.6", "alpha = 1.2",
                 "[controllers.tsmc_prototype]: parameter 'alpha' = 1.2 must be in (0, 1)"},
        BadStudy{"KOutOfRange", "k = 0.1", "k = 1.0", "parameter 'k' = 1 must be in [0, 1)"},
        BadStudy{"NegativeGain", "k_gain = 10000.0", "k_gain = -5.0",
                 "parameter 'k_gain[1]' = -5 must be > 0"},
        BadStudy{"UnknownLaw", "[controllers.ctsmc]", "[controllers.ctsmc]\nlaw = \"magic\"",
                 "unknown control law \"magic\""},
        BadStudy{"LogRate", "log_rate = 1000.0", "log_rate = 300.0",
                 "'run.log_rate': must divide control_rate"},
        BadStudy{"Integrator", "integrator = \"rk2\"", "integrator = \"rk9\"",
                 "'plant.integrator': unknown integrator 'rk9'"},
        BadStudy{"Switching", "k = 0.1\nfriction_hat",
                 "k = 0.1\nswitching = \"sometimes\"\nfriction_hat",
                 "'controllers.tsmc_prototype.switching'"},
        BadStudy{"MissingModel", "model = \"../models/mathworks-stewart.toml\"",
                 "model = \"../models/none.toml\"", "none.toml"},
        BadStudy{"TrajectoryType", "type = \"sinusoid\"", "type = \"spiral\"", "'trajectory.type'"},
        // Runs that would simulate nothing, or more than a run can do.
        BadStudy{"HugeDuration", "duration = 5.0", "duration = 1e300", "'run.duration'"},
        BadStudy{"TinyDuration", "duration = 5.0", "duration = 1e-7",
                 "'run.duration': must be at least one control period"},
        BadStudy{"TinyControlRate", "control_rate = 1000.0", "control_rate = 1e-9",
                 "'run.duration': must be at least one control period"},
        BadStudy{"HugeControlRate", "control_rate = 1000.0", "control_rate = 1e9",
                 "'run.control_rate'"},
        BadStudy{"HugeLog", "duration = 5.0", "duration = 5000.0", "'run.log_rate'"},
        // Numbers that are not finite, for any key.
        BadStudy{"NanStartPose", "start_pose = [0.0, 0.0, 2.0", "start_pose = [nan, 0.0, 2.0",
                 "'run.start_pose': must be a finite number"},
        BadStudy{"InfStartRate", "settling_band = 1e-3", "settling_band = 1e-3\nstart_rate = inf",
                 "'run.start_rate': must be a finite number"},
        BadStudy{"NanAmplitude", "amplitude = [0.25", "amplitude = [nan",
                 "'trajectory.amplitude': must be a finite number"},
        BadStudy{"InfFrequency", "frequency = 3.0", "frequency = inf",
                 "'trajectory.frequency': must be a finite number"},
        BadStudy{"NanOffset", "offset = [0.0, 0.0, 2.0", "offset = [0.0, nan, 2.0",
                 "'trajectory.offset': must be a finite number"},
        BadStudy{"NanPayloadOffset", "[sensor]", "[plant.payload]\ncom_offset = nan\n[sensor]",
                 "'plant.payload.com_offset': must be a finite number"},
        BadStudy{"InfPayloadInertia", "[sensor]", "[plant.payload]\ninertia = inf\n[sensor]",
                 "'plant.payload.inertia': must be a finite number"},
        BadStudy{"NanNoisePower", "velocity_noise_power = 1e-9", "velocity_noise_power = nan",
                 "'sensor.velocity_noise_power': must be a finite number"},
        BadStudy{"InfUncertainty", "[sensor]", "[uncertainty]\npayload_mass = [0.0, inf]\n[sensor]",
                 "'uncertainty.payload_mass': must be a finite number"},
        BadStudy{"NanPulse", "magnitude = 15000.0", "magnitude = nan",
                 "'plant.disturbance.magnitude': must be a finite number"},
        BadStudy{"InfPulseEnd", "end = 2.1", "end = inf", "'plant.disturbance.end'"},
        BadStudy{"InfT1", "type = \"sinusoid\"", "type = \"point_to_point\"\nt1 = inf",
                 "'trajectory.t1': must be a finite number"},
        // Impossible values.
        BadStudy{"NanSettlingBand", "settling_band = 1e-3", "settling_band = nan",
                 "'run.settling_band'"},
        BadStudy{"NegativeSettlingBand", "settling_band = 1e-3", "settling_band = -1.0",
                 "'run.settling_band': must be >= 0"},
        BadStudy{"LongFinalWindow", "settling_band = 1e-3",
                 "settling_band = 1e-3\nfinal_window = 6.0",
                 "'run.final_window': must not be longer than the run"},
        BadStudy{"UnreachableStart", "start_pose = [0.0, 0.0, 2.0", "start_pose = [0.0, 0.0, 5.0",
                 "'run.start_pose': is not a pose the platform can take: leg"},
        BadStudy{"UnreachableReference", "amplitude = [0.25, 0.25, 0.1",
                 "amplitude = [0.25, 0.25, 2.0",
                 "'trajectory': the reference leaves the workspace at t = "},
        BadStudy{"HugePayloadMass", "[sensor]", "[plant.payload]\nmass = 1e300\n[sensor]",
                 "'plant.payload.mass': must be at most 1e+09 kg"},
        BadStudy{"HugePayloadOffset", "[sensor]", "[plant.payload]\ncom_offset = 1e300\n[sensor]",
                 "'plant.payload.com_offset': must be at most 1000 m"},
        BadStudy{"HugeFriction", "friction = 1000.0", "friction = 1e300",
                 "'plant.friction': must be at most 1e+09 N"},
        BadStudy{"ExtendsADirectory", "seed = 1", "seed = 1\nextends = \".\"", "is a directory"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace stewartlab
