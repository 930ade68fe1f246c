// The [uncertainty] section of study files: every distribution form loads, and each bad value
// gives an error naming the key and what is allowed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "stewartlab/error.hpp"
#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/study/uncertainty_spec.hpp"

namespace stewartlab {
namespace {

// Loads the paper study with `text` appended through a study file extending it (written beside
// it, so that the relative paths resolve); returns the error message, empty if it loaded.
std::string load_extended(const std::string& text, LoadedStudy* out = nullptr) {
  const std::string path =
      STEWARTLAB_SOURCE_DIR "/studies/.test-uncertainty-" + std::to_string(getpid()) + ".toml";
  std::ofstream(path) << "extends = \"paper.toml\"\n" << text;
  std::string message;
  try {
    LoadedStudy s = load_study(path);
    if (out) *out = std::move(s);
  } catch (const InputError& err) {
    message = err.what();
  }
  std::filesystem::remove(path);
  return message;
}

TEST(UncertaintyFile, EveryFormLoads) {
  LoadedStudy s;
  ASSERT_EQ(load_extended(R"([uncertainty]
sampling = "sobol"
friction_coeff = { dist = "truncated_normal", mean = 1000, std = 100, low = 0, high = 2000, shared = false }
payload_mass = 50
noise_std_scale = [0.5, 2.0]
leg_mass_scale = { dist = "log_uniform", low = 0.8, high = 1.25 }
pulse_start = { dist = "uniform", low = 1.0, high = 3.0 }
start_position_error = { dist = "normal", mean = 0.0, std = 0.01 }
friction_hat_scale = { dist = "uniform", low = 0.8, high = 1.2, shared = false }
control_delay = [0, 3]
pose_noise_scale = [0.5, 2.0]
[sensor]
rate_bias = [0.001, 0, 0, 0, 0, 0]
pose_noise_std = 1e-4
[plant]
viscous_friction = 20.0
force_limit = [-20000.0, 30000.0]
control_delay = 2
)",
                          &s),
            "");
  const UncertaintySpec& u = s.spec.uncertainty;
  EXPECT_EQ(u.sampling, SamplingDesign::sobol);
  EXPECT_EQ(u[Quantity::friction_coeff].distribution.kind, Distribution::Kind::truncated_normal);
  EXPECT_FALSE(u[Quantity::friction_coeff].shared);
  EXPECT_EQ(u[Quantity::payload_mass].distribution.kind, Distribution::Kind::fixed);
  EXPECT_EQ(u[Quantity::payload_mass].distribution.quantile(0.3), 50.0);
  EXPECT_EQ(u[Quantity::noise_std_scale].distribution.high, 2.0);
  EXPECT_TRUE(u[Quantity::leg_mass_scale].shared);  // legs: shared unless told
  EXPECT_TRUE(u[Quantity::pulse_start].given);
  EXPECT_FALSE(u[Quantity::pulse_duration].given);
  EXPECT_FALSE(u[Quantity::start_position_error].shared);  // axes: one draw each
  EXPECT_EQ(s.spec.noise.rate_bias[0], 0.001);
  EXPECT_EQ(s.spec.noise.pose_noise_std, Vec6::Constant(1e-4));
  EXPECT_EQ(s.spec.conditions.friction.viscous, Vec6::Constant(20.0));
  EXPECT_EQ(s.spec.run.actuators.force_min, -20000.0);
  EXPECT_EQ(s.spec.run.actuators.force_max, 30000.0);
  EXPECT_EQ(s.spec.run.actuators.delay, 2);
  EXPECT_FALSE(u[Quantity::friction_hat_scale].shared);
  // [0, 3] of a whole-number quantity draws 0, 1, 2, 3 equally often.
  EXPECT_EQ(u[Quantity::control_delay].distribution.text(), "uniform(low=-0.5, high=3.5)");
  EXPECT_EQ(u[Quantity::pose_noise_scale].distribution.high, 2.0);
}

TEST(UncertaintyFile, OneForceLimitIsSymmetricAndTheActuatorsAreOffByDefault) {
  LoadedStudy s;
  ASSERT_EQ(load_extended("[plant]\nforce_limit = 25000.0\n", &s), "");
  EXPECT_EQ(s.spec.run.actuators.force_min, -25000.0);
  EXPECT_EQ(s.spec.run.actuators.force_max, 25000.0);
  EXPECT_EQ(s.spec.run.actuators.delay, 0);
  // Absent, they are neither applied nor written into the resolved configuration (so that a
  // study without them keeps its configuration, and a file it started can be resumed).
  const LoadedStudy paper = load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml");
  EXPECT_TRUE(std::isinf(paper.spec.run.actuators.force_max));
  EXPECT_EQ(paper.spec.run.actuators.delay, 0);
  EXPECT_EQ(paper.spec.resolved_config.find("force_limit"), std::string::npos);
  EXPECT_EQ(paper.spec.resolved_config.find("control_delay"), std::string::npos);
}

TEST(UncertaintyFile, ExtendedRobustnessStudyDrawsPerLegAndPerAxis) {
  const LoadedStudy s = load_study(STEWARTLAB_SOURCE_DIR "/studies/robustness-extended.toml");
  const UncertaintySpec& u = s.spec.uncertainty;
  EXPECT_EQ(u.sampling, SamplingDesign::latin_hypercube);
  EXPECT_FALSE(u[Quantity::friction_coeff].shared);
  EXPECT_TRUE(u[Quantity::pulse_magnitude].shared);
  EXPECT_EQ(u[Quantity::noise_std_scale].distribution.high, 3.0);  // from robustness.toml
  const auto columns = recorded_parameters(u);
  // 6 + 1 + 1 + 6 (the four always stored), 6 viscous, pulse 1 + 1 + 1, errors 3 + 3, bias 3.
  EXPECT_EQ(columns.size(), 32u);
}

struct BadUncertainty {
  const char* name;
  const char* text;
  const char* message;
};

void PrintTo(const BadUncertainty& c, std::ostream* os) { *os << c.name; }

class BadUncertaintyFile : public ::testing::TestWithParam<BadUncertainty> {};

TEST_P(BadUncertaintyFile, ErrorNamesTheKey) {
  const std::string message = load_extended(GetParam().text);
  ASSERT_FALSE(message.empty()) << "loaded without error";
  EXPECT_NE(message.find(GetParam().message), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    UncertaintyFile, BadUncertaintyFile,
    ::testing::Values(
        BadUncertainty{"Sampling", "[uncertainty]\nsampling = \"grid\"\n",
                       "'uncertainty.sampling': must be \"random\", \"latin_hypercube\" or "
                       "\"sobol\", got \"grid\""},
        BadUncertainty{"UnknownDistribution",
                       "[uncertainty]\npulse_start = { dist = \"cauchy\", low = 1, high = 2 }\n",
                       "'uncertainty.pulse_start.dist': unknown distribution \"cauchy\" "
                       "(allowed: fixed, uniform, normal, truncated_normal, log_uniform)"},
        BadUncertainty{"MissingParameter",
                       "[uncertainty]\nstart_angle_error = { dist = \"normal\", mean = 0 }\n",
                       "missing key 'uncertainty.start_angle_error.std'"},
        BadUncertainty{"UnknownParameter",
                       "[uncertainty]\npulse_duration = { dist = \"fixed\", value = 1, std = 2 }\n",
                       "unknown key 'uncertainty.pulse_duration.std'"},
        BadUncertainty{
            "SharedOnAScalar",
            "[uncertainty]\npayload_mass = { dist = \"fixed\", value = 1, shared = true }\n",
            "unknown key 'uncertainty.payload_mass.shared'"},
        BadUncertainty{
            "SharedNotBoolean",
            "[uncertainty]\nfriction_coeff = { dist = \"fixed\", value = 1, shared = 1 }\n",
            "'uncertainty.friction_coeff.shared': must be true or false"},
        BadUncertainty{
            "NormalBelowZero",
            "[uncertainty]\nfriction_coeff = { dist = \"normal\", mean = 1000, std = 100 }\n",
            "'uncertainty.friction_coeff': must not go below 0"},
        BadUncertainty{"TruncatedBelowZero",
                       "[uncertainty]\nviscous_friction = { dist = \"truncated_normal\", mean = 1, "
                       "std = 1, low = -1, high = 2 }\n",
                       "'uncertainty.viscous_friction': must not go below 0"},
        BadUncertainty{
            "NormalZeroStd",
            "[uncertainty]\nrate_bias_linear = { dist = \"normal\", mean = 0, std = 0 }\n",
            "'uncertainty.rate_bias_linear': normal(mean=0, std=0): normal needs std > 0"},
        BadUncertainty{"TruncatedEmpty",
                       "[uncertainty]\npulse_magnitude = { dist = \"truncated_normal\", mean = 1, "
                       "std = 1, low = 2, high = 2 }\n",
                       "truncated_normal needs low < high"},
        BadUncertainty{"LogUniformFromZero",
                       "[uncertainty]\npayload_inertia_scale = { dist = \"log_uniform\", low = 0, "
                       "high = 2 }\n",
                       "log_uniform needs 0 < low <= high"},
        BadUncertainty{"InvertedRange", "[uncertainty]\npayload_com_offset = [0.1, -0.1]\n",
                       "'uncertainty.payload_com_offset': uniform(low=0.1, high=-0.1): uniform "
                       "needs low <= high"},
        BadUncertainty{"PerLegMassToZero",
                       "[uncertainty]\nleg_mass_scale = { dist = \"uniform\", low = 0, high = 1, "
                       "shared = false }\n",
                       "'uncertainty.leg_mass_scale': drawn per leg must stay above 0"},
        BadUncertainty{"UnknownQuantity", "[uncertainty]\ndisturbance_magnitude = [0, 1]\n",
                       "unknown key 'uncertainty.disturbance_magnitude'"},
        BadUncertainty{"PoseNoise", "[sensor]\npose_noise_std = -1.0\n",
                       "'sensor.pose_noise_std': must be >= 0"},
        BadUncertainty{"ViscousFriction", "[plant]\nviscous_friction = -1.0\n",
                       "'plant.viscous_friction': must be >= 0"},
        BadUncertainty{"ForceLimitNegative", "[plant]\nforce_limit = -100.0\n",
                       "'plant.force_limit': must be one force L > 0 (N: the limits -L .. L) or "
                       "[min, max] with min < max, got -100"},
        BadUncertainty{"ForceLimitInverted", "[plant]\nforce_limit = [5000.0, -5000.0]\n",
                       "'plant.force_limit': must be one force L > 0 (N: the limits -L .. L) or "
                       "[min, max] with min < max, got [5000, -5000]"},
        BadUncertainty{"ForceLimitThreeNumbers", "[plant]\nforce_limit = [1.0, 2.0, 3.0]\n",
                       "'plant.force_limit': must have 2 numbers, got 3"},
        BadUncertainty{"ForceLimitText", "[plant]\nforce_limit = \"tight\"\n",
                       "'plant.force_limit': must be a number"},
        BadUncertainty{"ControlDelayNegative", "[plant]\ncontrol_delay = -1\n",
                       "'plant.control_delay': must be a whole number of control periods, 0 .. "
                       "10000, got -1"},
        BadUncertainty{"ControlDelayTooLong", "[plant]\ncontrol_delay = 20000\n",
                       "'plant.control_delay': must be a whole number of control periods, 0 .. "
                       "10000, got 20000"},
        BadUncertainty{"ControlDelayFraction", "[plant]\ncontrol_delay = 1.5\n",
                       "'plant.control_delay': must be an integer"},
        BadUncertainty{"DrawnDelayFraction", "[uncertainty]\ncontrol_delay = [0.5, 2]\n",
                       "'uncertainty.control_delay': must be a whole number of control periods "
                       "or [low, high] of whole numbers, got [0.5, 2]"},
        BadUncertainty{"DrawnDelayNegative", "[uncertainty]\ncontrol_delay = [-1, 2]\n",
                       "'uncertainty.control_delay': draws must round to 0 .. 10000 control "
                       "periods, got uniform(low=-1.5, high=2.5)"},
        BadUncertainty{"DrawnDelayNormal",
                       "[uncertainty]\ncontrol_delay = { dist = \"normal\", mean = 2, std = 1 }\n",
                       "'uncertainty.control_delay': draws must round to 0 .. 10000 control "
                       "periods, got normal(mean=2, std=1) (a normal is unbounded: use "
                       "truncated_normal with low >= -0.5)"},
        BadUncertainty{"DrawnDelayShared",
                       "[uncertainty]\ncontrol_delay = { dist = \"fixed\", value = 1, shared = "
                       "true }\n",
                       "unknown key 'uncertainty.control_delay.shared'"},
        BadUncertainty{"FrictionHatScaleNegative",
                       "[uncertainty]\nfriction_hat_scale = { dist = \"normal\", mean = 1, std = "
                       "0.1 }\n",
                       "'uncertainty.friction_hat_scale': must not go below 0"},
        BadUncertainty{"PoseNoiseScaleNegative", "[uncertainty]\npose_noise_scale = [-1.0, 1.0]\n",
                       "'uncertainty.pose_noise_scale': must not go below 0"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace stewartlab
