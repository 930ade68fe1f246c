// Study files: the paper study loads with the paper's values, the resolved configuration holds
// the defaults, and bad files give errors naming the key.
#include "stewartlab/parsers/study_file.hpp"

#include <gtest/gtest.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "stewartlab/control/robust_nonlinear.hpp"
#include "stewartlab/control/tsmc_prototype.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/runner/study_runner.hpp"

namespace stewartlab {
namespace {

// The parameters a controller's law was read with, if it is a law with parameters `P`.
template <class P>
const P* params_of(const ControllerSpec& c) {
  const auto* setup = dynamic_cast<const LawSetupOf<P>*>(c.setup.get());
  return setup ? &setup->params : nullptr;
}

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
  EXPECT_DOUBLE_EQ(s.spec.run.duration, 5.0);
  EXPECT_DOUBLE_EQ(s.spec.conditions.friction.coulomb[3], 1000.0);
  EXPECT_DOUBLE_EQ(s.spec.conditions.disturbance.magnitude[0], 15000.0);
  EXPECT_DOUBLE_EQ(s.spec.conditions.disturbance.start, 2.0);
  EXPECT_DOUBLE_EQ(s.spec.conditions.disturbance.end, 2.1);
  bool found = false;
  for (const auto& c : s.spec.controllers) {
    if (const auto* p = params_of<TsmcPrototypeParams>(c)) {
      found = true;
      EXPECT_DOUBLE_EQ(p->tsm.alpha, 0.6);
      EXPECT_DOUBLE_EQ(p->tsm.beta, 0.6);
      EXPECT_DOUBLE_EQ(p->tsm.K1[0], 5000.0);
      EXPECT_DOUBLE_EQ(p->tsm.K2[5], 5000.0);
      EXPECT_DOUBLE_EQ(p->robust.epsilon, 0.01);
      EXPECT_DOUBLE_EQ(p->friction_hat[2], 900.0);
    }
    if (const auto* p = params_of<RobustNonlinearParams>(c)) {
      EXPECT_DOUBLE_EQ(p->K[0], 10000.0);
    }
  }
  EXPECT_TRUE(found);
  // The resolved configuration carries values the file left to defaults.
  EXPECT_NE(s.spec.resolved_config.find("constraint_tolerance"), std::string::npos);
  EXPECT_NE(s.spec.resolved_config.find("[platform_model"), std::string::npos);
}

TEST(StudyFile, PlantOverrideIsValidatedAndRecorded) {
  StudyOverrides o;
  o.plant = "task_space";
  const LoadedStudy s = load_study(kPaper, o);
  EXPECT_EQ(s.spec.plant, PlantKind::task_space);
  EXPECT_NE(s.spec.resolved_config.find("type = 'task_space'"), std::string::npos)
      << s.spec.resolved_config;
  o.plant = "fast";
  try {
    load_study(kPaper, o);
    FAIL() << "loaded with plant 'fast'";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("'plant.type'"), std::string::npos) << err.what();
  }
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
  EXPECT_DOUBLE_EQ(s.spec.run.duration, 1.5);
  ASSERT_EQ(s.spec.controllers.size(), 1u);
  EXPECT_EQ(s.spec.controllers[0].law, "ctsmc");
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
  EXPECT_DOUBLE_EQ(robust.spec.uncertainty[Quantity::friction_coeff].distribution.low, 500.0);
  EXPECT_DOUBLE_EQ(robust.spec.uncertainty[Quantity::leg_mass_scale].distribution.high, 1.3);
  EXPECT_DOUBLE_EQ(robust.spec.conditions.payload.com_offset.z(), 0.1);
  EXPECT_DOUBLE_EQ(robust.spec.conditions.friction.coulomb[0], 1000.0);

  const LoadedStudy rho = load_study(STEWARTLAB_SOURCE_DIR "/studies/paper-rho.toml");
  ASSERT_EQ(rho.spec.controllers.size(), 8u);  // its own laws only
  for (const auto& c : rho.spec.controllers) {
    EXPECT_TRUE(c.law == "tsmc_prototype" || c.law == "robust_nonlinear") << c.name;
    EXPECT_TRUE(params_of<TsmcPrototypeParams>(c) || params_of<RobustNonlinearParams>(c)) << c.name;
  }
}

TEST(StudyFile, SampledLoopWarningsNameTheLawsWithVAndAreRecorded) {
  const LoadedStudy s = load_study(kPaper);
  // The paper's epsilon gives a layer of 1e-6 m/s: both laws with v are flagged, no other.
  // Controllers in the study file's order: tsmc_prototype, then robust_nonlinear.
  ASSERT_EQ(s.spec.warnings.size(), 2u);
  EXPECT_NE(s.spec.warnings[0].find("(tsmc_prototype)"), std::string::npos);
  EXPECT_NE(s.spec.warnings[1].find("(robust_nonlinear)"), std::string::npos);
  const toml::table config = toml::parse(s.spec.resolved_config);
  const auto* recorded = config["study"]["controllers"]["tsmc_prototype"]["warnings"].as_array();
  ASSERT_NE(recorded, nullptr);
  EXPECT_EQ(recorded->at(0).value<std::string>(), s.spec.warnings[0]);
  EXPECT_FALSE(config["study"]["controllers"]["ctsmc"]["warnings"]);
}

TEST(StudyFile, ControlRateOverrideKeepsTheLogRateItDivides) {
  StudyOverrides o;
  o.control_rate = 20000.0;
  const LoadedStudy s = load_study(kPaper, o);
  EXPECT_DOUBLE_EQ(s.spec.run.control_rate, 20000.0);
  EXPECT_EQ(s.spec.run.log_every, 20);  // the file's 1 kHz log
  o.control_rate = 500.0;                 // below the log rate: logged at the control rate
  EXPECT_EQ(load_study(kPaper, o).spec.run.log_every, 1);
}

// The bound on the reference's frequency (a fifth of the Nyquist rate) moves with the control
// rate: 628 rad/s (just under 100 Hz) is followed at 1 kHz, 1000 rad/s only at a faster rate.
TEST(StudyFile, AReferenceUpToAFifthOfTheNyquistRateIsAccepted) {
  StudyOverrides o;
  o.settings = {"trajectory.frequency=628.0"};
  EXPECT_NO_THROW(load_study(kPaper, o));
  o.settings = {"trajectory.frequency=1000.0"};
  EXPECT_THROW(load_study(kPaper, o), InputError);
  o.control_rate = 2000.0;
  EXPECT_NO_THROW(load_study(kPaper, o));
}

TEST(StudyFile, ControlRateStudyRunsThePapersLawsWithV) {
  const toml::table paper = toml::parse(load_study(kPaper).spec.resolved_config);
  const toml::table rate = toml::parse(
      load_study(STEWARTLAB_SOURCE_DIR "/studies/paper-control-rate.toml").spec.resolved_config);
  const auto* laws = rate["study"]["controllers"].as_table();
  ASSERT_NE(laws, nullptr);
  ASSERT_EQ(laws->size(), 2u);
  for (const char* law : {"tsmc_prototype", "robust_nonlinear"}) {
    EXPECT_EQ(*rate["study"]["controllers"][law].as_table(),
              *paper["study"]["controllers"][law].as_table())
        << law;
  }
}

// A study beside paper.toml that extends it; removed when it goes out of scope.
struct ChildStudy {
  std::string path;
  ChildStudy(const std::string& name, const std::string& text)
      : path(STEWARTLAB_SOURCE_DIR "/studies/.test-" + name + "-" + std::to_string(getpid()) +
             ".toml") {
    std::ofstream(path) << "extends = \"paper.toml\"\nname = \"" << name << "\"\n" << text;
  }
  ~ChildStudy() { std::filesystem::remove(path); }
  std::string error() const {
    try {
      load_study(path);
    } catch (const InputError& err) {
      return err.what();
    }
    return "";
  }
};

TEST(StudyFile, ExtendsReplacesATableOfAnotherType) {
  const ChildStudy child("p2p",
                         "[trajectory]\ntype = \"point_to_point\"\n"
                         "goal = [0.1, 0.0, 2.0, 0.0, 0.0, 0.0]\nt1 = 2.0\n");
  const LoadedStudy s = load_study(child.path);  // the parent's amplitude is not inherited
  const auto& p2p = dynamic_cast<const PointToPointTrajectory&>(*s.spec.trajectory);
  EXPECT_DOUBLE_EQ(p2p.goal[0], 0.1);
  EXPECT_DOUBLE_EQ(p2p.t1, 2.0);
  // [plant] of another type merges: the plate variant keeps the parent's friction.
  const ChildStudy plate("plate", "[plant]\ntype = \"plate\"\n");
  EXPECT_DOUBLE_EQ(load_study(plate.path).spec.conditions.friction.coulomb[0], 1000.0);
}

TEST(StudyFile, ExtendsReplacesATrajectoryWhoseBaseLeftTheTypeAtItsDefault) {
  // tests/data/plate-study.toml gives an amplitude and no type (a sinusoid by default).
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("stewartlab-p2p-" + std::to_string(getpid()) + ".toml"))
                               .string();
  std::ofstream(path) << "extends = \"" STEWARTLAB_SOURCE_DIR "/tests/data/plate-study.toml\"\n"
                      << "[trajectory]\ntype = \"point_to_point\"\nt1 = 0.1\n";
  const LoadedStudy s = load_study(path);
  std::filesystem::remove(path);
  const auto& p2p = dynamic_cast<const PointToPointTrajectory&>(*s.spec.trajectory);
  EXPECT_DOUBLE_EQ(p2p.t1, 0.1);
  EXPECT_EQ(s.spec.resolved_config.find("amplitude"), std::string::npos);
}

TEST(StudyFile, ExtendsReplacesATableThatSaysReplace) {
  const ChildStudy child("replace", "[plant]\nreplace = true\ntype = \"simbody\"\n");
  const LoadedStudy s = load_study(child.path);
  // The parent's friction and [plant.disturbance] are gone with its [plant].
  EXPECT_DOUBLE_EQ(s.spec.conditions.friction.coulomb[0], 0.0);
  EXPECT_DOUBLE_EQ(s.spec.conditions.disturbance.magnitude[0], 0.0);
  EXPECT_EQ(s.spec.resolved_config.find("replace ="), std::string::npos);
  // Without it the tables merge: the parent's friction stays.
  const ChildStudy merged("merge", "[plant]\nreplace = false\nintegrator = \"rk3\"\n");
  EXPECT_DOUBLE_EQ(load_study(merged.path).spec.conditions.friction.coulomb[0], 1000.0);
  const ChildStudy bad("bad-replace", "[plant]\nreplace = \"yes\"\n");
  EXPECT_NE(bad.error().find(bad.path + ": key 'plant.replace': must be true or false"),
            std::string::npos)
      << bad.error();
}

TEST(StudyFile, ErrorsAtAnInheritedKeyNameTheChild) {
  // The parent's log_rate (1 kHz) does not divide the child's control rate.
  const ChildStudy child("rate", "[run]\ncontrol_rate = 300.0\n");
  const std::string message = child.error();
  EXPECT_NE(message.find("paper.toml:"), std::string::npos) << message;
  EXPECT_NE(message.find("(inherited by " + child.path + "): key 'run.log_rate'"),
            std::string::npos)
      << message;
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
        BadStudy{"NegativeCrosscheckEvery", "type = \"simbody\"",
                 "type = \"task_space\"\ncrosscheck_every = -1",
                 "'plant.crosscheck_every': must be >= 0"},
        BadStudy{"FractionalCrosscheckEvery", "type = \"simbody\"",
                 "type = \"task_space\"\ncrosscheck_every = 2.5",
                 "'plant.crosscheck_every': must be an integer"},
        BadStudy{"ZeroCrosscheckTolerance", "type = \"simbody\"",
                 "type = \"task_space\"\ncrosscheck_tolerance = 0.0",
                 "'plant.crosscheck_tolerance': must be a positive number"},
        BadStudy{"HugePreload", "[controllers.leg_pid]", "[controllers.leg_pid]\npreload = 1e300",
                 "key 'controllers.leg_pid.preload': must be at most 1e+09 N in magnitude, got 1e+300"},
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
                 "'controllers.ctsmc.law': unknown control law \"magic\" (registered: "
                 "computed_torque, ctsmc, leg_pid, robust_nonlinear, tsmc_prototype)"},
        BadStudy{"LogRate", "log_rate = 1000.0", "log_rate = 300.0",
                 "'run.log_rate': must be at most control_rate and divide it"},
        BadStudy{"LogRateAboveControlRate", "log_rate = 1000.0", "log_rate = 2000.0",
                 "'run.log_rate': must be at most control_rate and divide it"},
        // A reference the 1 kHz loop cannot follow: above 100 Hz (628 rad/s), or with
        // derivatives that are not finite numbers.
        BadStudy{"HugeFrequency", "frequency = 3.0", "frequency = 1e200",
                 "'trajectory.frequency': axis 1: 1e+200 rad/s is above what the control rate "
                 "resolves: at most 628.319 rad/s (100 Hz"},
        BadStudy{"FrequencyAboveAFifthOfNyquist", "frequency = 3.0",
                 "frequency = [3.0, 3.0, 3.0, 3.0, 3.0, 630.0]",
                 "'trajectory.frequency': axis 6: 630 rad/s is above"},
        BadStudy{"InfiniteAcceleration", "amplitude = [0.25", "amplitude = [1e308",
                 "'trajectory.amplitude': axis 1: the reference's velocity or acceleration"},
        BadStudy{"ShortMove", "type = \"sinusoid\"", "type = \"point_to_point\"\nt1 = 0.009",
                 "'trajectory.t1': the move (t1 - t0 = 0.009 s) is shorter than the control "
                 "rate resolves: at least 0.01 s"},
        BadStudy{"InfiniteMoveAcceleration", "type = \"sinusoid\"",
                 "type = \"point_to_point\"\ngoal = 1e305\nt1 = 0.01",
                 "'trajectory.goal': the move's velocity or acceleration"},
        // A duration control_steps() would round to another one.
        BadStudy{"FractionalDuration", "duration = 5.0", "duration = 5.0004",
                 "'run.duration': must be a whole number of control periods (1 / "
                 "run.control_rate = 0.001 s), got 5.0004 s = 5000.4 periods"},
        BadStudy{"Integrator", "integrator = \"rk3\"", "integrator = \"rk9\"",
                 "'plant.integrator': unknown integrator 'rk9'"},
        BadStudy{"Switching", "k = 0.1\nfriction_hat",
                 "k = 0.1\nswitching = \"sometimes\"\nfriction_hat",
                 "'controllers.tsmc_prototype.switching'"},
        BadStudy{"BoundaryLayerWithoutPhi", "k = 0.1\nfriction_hat",
                 "k = 0.1\nswitching = \"boundary_layer\"\nfriction_hat",
                 "'controllers.tsmc_prototype.phi': required with switching = "
                 "\"boundary_layer\""},
        BadStudy{"BoundaryLayerNegativePhi", "k = 0.1\nfriction_hat",
                 "k = 0.1\nswitching = \"boundary_layer\"\nphi = -0.01\nfriction_hat",
                 "'controllers.tsmc_prototype.phi': must be a positive number"},
        BadStudy{"PhiWithoutBoundaryLayer", "k = 0.1\nfriction_hat",
                 "k = 0.1\nphi = 0.01\nfriction_hat",
                 "unknown key 'controllers.tsmc_prototype.phi'"},
        BadStudy{"MissingModel", "model = \"../models/mathworks-stewart.toml\"",
                 "model = \"../models/none.toml\"", "none.toml"},
        BadStudy{"TrajectoryType", "type = \"sinusoid\"", "type = \"spiral\"", "'trajectory.type'"},
        BadStudy{"PlantType", "type = \"simbody\"", "type = \"fast\"",
                 "'plant.type': must be \"simbody\""},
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
