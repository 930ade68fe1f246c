// `stewartlab laws`: every registered law with every parameter, its default as a study would get
// it, and its unit; an unknown name is invalid input (exit 2) naming the registered laws; and
// `simulate --help` names them all.
#include <gtest/gtest.h>

#include <sstream>

#include "stewartlab/laws/law_registry.hpp"
#include "support/run_cli.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::Result;
using testing::run_cli;

// The output's line for parameter `key` of law `law`, split into words.
std::vector<std::string> parameter_line(const std::string& out, const std::string& law,
                                        const std::string& key) {
  std::istringstream lines(out);
  std::string line;
  bool in_law = false;
  while (std::getline(lines, line)) {
    if (line.rfind(law + ": ", 0) == 0) in_law = true;
    if (in_law && line.rfind("  " + key + " ", 0) == 0) {
      std::istringstream words(line);
      std::vector<std::string> out_words;
      for (std::string w; words >> w;) out_words.push_back(w);
      return out_words;
    }
    if (in_law && line.empty()) break;
  }
  return {};
}

TEST(LawsCommand, ListsEveryLawAndParameter) {
  const Result r = run_cli("laws");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& name : law_registry().names()) {
    for (const LawParameter& p : law_registry().find(name).parameters) {
      EXPECT_FALSE(parameter_line(r.out, name, p.key).empty()) << name << "." << p.key;
    }
  }
}

TEST(LawsCommand, GivesDefaultsAndUnits) {
  const Result r = run_cli("laws tsmc_prototype leg_pid");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("ctsmc:"), std::string::npos) << "only the laws asked for";
  EXPECT_EQ(parameter_line(r.out, "tsmc_prototype", "alpha"),
            (std::vector<std::string>{"alpha", "0.6", "1", "p1/p2", "of", "the", "terminal",
                                      "sliding", "surface,", "in", "(0,", "1)"}));
  const auto epsilon = parameter_line(r.out, "tsmc_prototype", "epsilon");
  ASSERT_GE(epsilon.size(), 3u);
  EXPECT_EQ(epsilon[1], "0.01");
  // The demo's preload for the default model: (m_upper + m_lower + 1.3 m_plate / 6) g.
  const PlatformModel& m = testing::default_model();
  const double preload =
      (m.upper_leg.mass + m.lower_leg.mass + 1.3 * m.plate.mass / 6.0) * m.gravity.norm();
  const auto line = parameter_line(r.out, "leg_pid", "preload");
  ASSERT_GE(line.size(), 3u);
  EXPECT_NEAR(std::stod(line[1]), preload, 1e-9 * preload);
  EXPECT_EQ(line[2], "N");
}

TEST(LawsCommand, UnknownLawIsInvalidInput) {
  const Result r = run_cli("laws magic");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown control law \"magic\" (registered: computed_torque, ctsmc, "
                       "leg_pid, robust_nonlinear, tsmc_prototype)"),
            std::string::npos)
      << r.err;
}

// The help's list of laws comes from the registry: a law added there is named without an edit.
TEST(LawsCommand, SimulateHelpNamesEveryRegisteredLaw) {
  const Result r = run_cli("simulate --help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string names;
  for (const std::string& name : law_registry().names()) names += (names.empty() ? "" : ", ") + name;
  // Boost.Program_options wraps the description: compare with its whitespace folded.
  std::string help;
  std::istringstream words(r.out);
  for (std::string w; words >> w;) help += (help.empty() ? "" : " ") + w;
  EXPECT_NE(help.find("registered laws (" + names + ";"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace stewartlab
