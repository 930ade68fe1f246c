// `stewartlab model` end to end: JSON fields and values, and each kind of bad input gives its
// message on stderr and exit code 2.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <fstream>
#include <nlohmann/json.hpp>

#include "stewartlab/nominal/nominal_terms.hpp"
#include "support/run_cli.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::Result;
using testing::run_cli;

TEST(ModelCommand, JsonHasTheContractFieldsAndValues) {
  const Result r =
      run_cli("model --pose 0.1,-0.05,2.1,0.05,-0.02,0.1 --rate 0.1,0,0,0,0.2,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"platform", "base_points", "top_points", "rotation", "leg_lengths",
                          "leg_rates", "J", "M0", "C0", "G0"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(j["platform"]["mass"].get<double>(), 1216.93);
  EXPECT_EQ(j["platform"]["inertia"].size(), 3u);
  EXPECT_EQ(j["base_points"].size(), 6u);
  EXPECT_EQ(j["top_points"][0].size(), 3u);
  EXPECT_EQ(j["rotation"].size(), 3u);
  EXPECT_EQ(j["J"].size(), 6u);
  EXPECT_EQ(j["M0"][5].size(), 6u);
  EXPECT_EQ(j["G0"].size(), 6u);
  // Leg lengths printed are the distances between the printed points at the printed pose.
  Vec6 q;
  q << 0.1, -0.05, 2.1, 0.05, -0.02, 0.1;
  Mat3 R;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) R(i, k) = j["rotation"][i][k].get<double>();
  for (int i = 0; i < 6; ++i) {
    Vec3 b, a;
    for (int k = 0; k < 3; ++k) {
      b[k] = j["base_points"][i][k].get<double>();
      a[k] = j["top_points"][i][k].get<double>();
    }
    EXPECT_NEAR(j["leg_lengths"][i].get<double>(), (q.head<3>() + R * a - b).norm(), 1e-12);
  }
}

TEST(ModelCommand, StaticsAndTaskInertiaOfTheFullPlant) {
  const Result r = run_cli("model --pose 0.1,0,2.1,0,0.05,0 --statics --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["static_forces"].size(), 6u);
  ASSERT_EQ(j["task_inertia"].size(), 6u);
  // The legs add weight and inertia to the plate's: each static force exceeds the plate-only
  // J^-T G0 (the legs push up too), and the Z inertia exceeds the plate's mass.
  Mat6 J;
  Vec6 G0;
  for (int i = 0; i < 6; ++i) {
    G0[i] = j["G0"][i].get<double>();
    for (int k = 0; k < 6; ++k) J(i, k) = j["J"][i][k].get<double>();
  }
  const Vec6 plate_only = J.transpose().partialPivLu().solve(G0);
  for (int i = 0; i < 6; ++i) EXPECT_GT(j["static_forces"][i].get<double>(), plate_only[i]);
  EXPECT_GT(j["task_inertia"][2][2].get<double>(), j["M0"][2][2].get<double>());
  // Without --statics the field is absent (it costs a Simbody solve).
  const Result plain = run_cli("model --pose 0,0,2,0,0,0 --json");
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("static_forces"));
}

TEST(ModelCommand, TableWithoutJson) {
  const Result r = run_cli("model --pose 0,0,2,0,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("condition number of J"), std::string::npos);
  EXPECT_NE(r.out.find("3.1538"), std::string::npos) << r.out;
}

TEST(ModelCommand, HelpExitsZero) {
  const Result r = run_cli("model --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--pose"), std::string::npos);
}

struct BadInput {
  const char* name;
  const char* args;
  const char* message;
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.args; }

class ModelCommandBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ModelCommandBadInput, ClearErrorAndExitCode2) {
  const Result r = run_cli(GetParam().args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    ModelCommand, ModelCommandBadInput,
    ::testing::Values(BadInput{"WrongCount", "model --pose 0,0,2,0,0",
                               "expected 6 comma-separated numbers, got 5"},
                      BadInput{"NotANumber", "model --pose 0,0,two,0,0,0",
                               "item 3 'two' is not a finite number"},
                      BadInput{"BadRate", "model --pose 0,0,2,0,0,0 --rate 1,2,3", "--rate"},
                      BadInput{"OutsideStroke", "model --pose 0,0,4.6,0,0,0", "outside the stroke"},
                      BadInput{"Singular", "model --pose 0,0,2,0,0,1.5707963267948966", "singular"},
                      BadInput{"MissingPose", "model --json", "pose"},
                      BadInput{"UnknownOption", "model --pose 0,0,2,0,0,0 --colour red", "colour"},
                      BadInput{"MissingModel", "model --model /nonexistent.toml --pose 0,0,2,0,0,0",
                               "/nonexistent.toml"},
                      BadInput{"UnknownCommand", "frobnicate", "unknown command 'frobnicate'"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ModelCommand, HugeRatesKeepTheTableColumnsApart) {
  const Result r = run_cli("model --pose 0,0,2,0,0,0 --rate 1e100,1e100,1e100,1e100,1e100,1e100");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    int leg;
    double length, rate;
    if (line.size() > 3 && line[2] >= '1' && line[2] <= '6' && line[0] == ' ') {
      ASSERT_TRUE(fields >> leg >> length >> rate) << line;
      EXPECT_TRUE(length > 2.0 && length < 5.0) << line;
      ++rows;
    }
  }
  EXPECT_EQ(rows, 6) << r.out;
}

TEST(ModelCommand, RatesWhoseTermsOverflowAreRefused) {
  const Result r = run_cli("model --pose 0,0,2,0,0,0 --rate 1e308,0,0,0,1e308,0 --json");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find("--rate"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("null"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace stewartlab
