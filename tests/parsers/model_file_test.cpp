// Model files: the default file loads with the reference's numbers, and each kind of bad file
// gives an InputError naming the file and the key.
#include "stewartlab/parsers/model_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "stewartlab/error.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

const std::string kDefaultPath = STEWARTLAB_SOURCE_DIR "/models/mathworks-stewart.toml";

std::string default_text() {
  std::ifstream in(kDefaultPath);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The default file with `from` replaced by `to` (which must occur), written to a temp file.
std::string variant(const std::string& from, const std::string& to) {
  std::string text = default_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const auto path =
      std::filesystem::temp_directory_path() /
      ("stewartlab-model-" + std::to_string(std::hash<std::string>{}(text)) + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

// Loads `path` and returns the error message (empty if it loaded).
std::string load_error(const std::string& path) {
  try {
    load_platform_model(path);
  } catch (const InputError& err) {
    return err.what();
  }
  return "";
}

TEST(ModelFile, DefaultFileHasTheReferenceNumbers) {
  const PlatformModel& m = testing::default_model();
  EXPECT_EQ(m.name, "mathworks-stewart");
  EXPECT_DOUBLE_EQ(m.plate.mass, 1216.93);
  EXPECT_DOUBLE_EQ(m.plate.inertia(0, 0), 304.485);
  EXPECT_DOUBLE_EQ(m.plate.inertia(2, 2), 608.463);
  EXPECT_DOUBLE_EQ(m.lower_leg.mass, 92.111);
  EXPECT_DOUBLE_EQ(m.upper_leg.mass, 51.812);
  // Base point of leg 3 at 117.5 deg on the 3 m circle; top point of leg 4 at 170 deg, 1 m.
  const double d = std::acos(-1.0) / 180.0;
  EXPECT_NEAR(m.base_points[2].x(), 3.0 * std::cos(117.5 * d), 1e-15);
  EXPECT_NEAR(m.top_points[3].y(), std::sin(170.0 * d), 1e-15);
  EXPECT_DOUBLE_EQ(m.home_pose[2], 2.0);
  // The cylinder formula of the reference for the plate: m = pi rho r^2 t.
  EXPECT_NEAR(m.plate.mass, std::acos(-1.0) * 76e3 / 9.81 * 1.0 * 0.05, 0.01);
}

struct BadModelCase {
  const char* name;
  const char* from;
  const char* to;
  std::vector<std::string> message_parts;
};

void PrintTo(const BadModelCase& c, std::ostream* os) { *os << c.name; }

class BadModelFile : public ::testing::TestWithParam<BadModelCase> {};

TEST_P(BadModelFile, GivesAClearError) {
  const BadModelCase& c = GetParam();
  const std::string path = variant(c.from, c.to);
  const std::string message = load_error(path);
  ASSERT_FALSE(message.empty()) << "loaded without error";
  EXPECT_NE(message.find(path), std::string::npos) << message;
  for (const auto& part : c.message_parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    ModelFile, BadModelFile,
    ::testing::Values(
        BadModelCase{"UnknownKey",
                     "mass = 1216.93",
                     "mass = 1216.93\ncolour = 3",
                     {"unknown key 'plate.colour'"}},
        BadModelCase{"MissingKey", "mass = 92.111", "", {"missing key 'leg.lower.mass'"}},
        BadModelCase{"WrongType",
                     "mass = 1216.93",
                     "mass = \"heavy\"",
                     {"'plate.mass'", "must be a number", "string"}},
        BadModelCase{
            "NegativeMass", "mass = 1216.93", "mass = -1.0", {"'plate.mass'", "positive", "-1"}},
        BadModelCase{"NegativeMoment",
                     "[304.485, 304.485, 608.463]",
                     "[304.485, -304.485, 608.463]",
                     {"'plate.inertia'", "positive"}},
        BadModelCase{"NonPhysicalInertia",
                     "[304.485, 304.485, 608.463]",
                     "[304.485, 304.485, 900.0]",
                     {"'plate.inertia'", "not a physical"}},
        BadModelCase{"CoincidentPoints",
                     "[-2.5, 2.5, 117.5",
                     "[-2.5, -2.5, 117.5",
                     {"'base.angles_deg'", "legs 1 and 2 coincide"}},
        BadModelCase{"WrongCount",
                     "[-2.5, 2.5, 117.5, 122.5, -122.5, -117.5]",
                     "[-2.5, 2.5, 117.5, 122.5, -122.5]",
                     {"'base.angles_deg'", "must have 6 numbers, got 5"}},
        BadModelCase{"StrokeInverted",
                     "max_length = 4.7307",
                     "max_length = 2.0",
                     {"'leg.stroke.max_length'", "greater than min_length"}},
        BadModelCase{"HomeUnreachable",
                     "home_height = 2.0",
                     "home_height = 5.0",
                     {"home pose", "outside the stroke"}},
        BadModelCase{"CentreOffPart",
                     "com_from_top_joint = 1.182675",
                     "com_from_top_joint = 3.0",
                     {"'leg.upper.com_from_top_joint'", "length"}},
        BadModelCase{"NanAngle",
                     "[-2.5, 2.5, 117.5",
                     "[nan, 2.5, 117.5",
                     {"'base.angles_deg'", "must be a finite number"}},
        BadModelCase{"InfGravity",
                     "[0.0, 0.0, -9.81]",
                     "[0.0, 0.0, -inf]",
                     {"'gravity'", "must be a finite number"}},
        BadModelCase{"HugePlateMass",
                     "mass = 1216.93",
                     "mass = 1e308",
                     {"'plate.mass'", "must be at most 1e+09 kg"}},
        BadModelCase{"HugeLegInertia",
                     "inertia_transverse = 43.024",
                     "inertia_transverse = 1e300",
                     {"'leg.lower.inertia_transverse'", "must be at most"}},
        BadModelCase{"HugeAngle",
                     "[-2.5, 2.5, 117.5",
                     "[1e300, 2.5, 117.5",
                     {"'base.angles_deg'", "must be at most 360 degrees"}},
        BadModelCase{"HugeRadius",
                     "radius = 3.0",
                     "radius = 1e200",
                     {"'base.radius'", "must be at most 1000 m"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ModelFile, SyntaxErrorNamesLineAndColumn) {
  const std::string message = load_error(variant("mass = 1216.93", "mass = = 1216.93"));
  const std::string text = default_text();
  const auto line = 1 + std::count(text.begin(), text.begin() + text.find("mass = 1216.93"), '\n');
  EXPECT_NE(message.find(":" + std::to_string(line) + ":"), std::string::npos) << message;
}

TEST(ModelFile, MissingFileIsAnInputError) {
  const std::string message = load_error("/nonexistent/model.toml");
  EXPECT_NE(message.find("/nonexistent/model.toml"), std::string::npos) << message;
}

}  // namespace
}  // namespace stewartlab
