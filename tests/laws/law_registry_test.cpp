// The law registry: the built-in laws are there, names clash and unknown names are errors that
// say what is registered, and each law's listed parameters are exactly the keys its reader
// resolves (so `stewartlab laws` lists every parameter, with the default a study would get).
#include "stewartlab/laws/law_registry.hpp"

#include <gtest/gtest.h>

#include <set>

#include "stewartlab/error.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

// A law with no controller: enough to exercise the registry.
class ZeroSetup final : public LawSetup {
 public:
  std::unique_ptr<Controller> make(const PlatformModel&) const override { return nullptr; }
};

LawEntry zero_law(const std::string& name) {
  return {name, "zero forces", {}, [](TomlReader&, const PlatformModel&, const std::string&) {
            return std::make_shared<const ZeroSetup>();
          }};
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& err) {
    return err.what();
  }
  return "";
}

TEST(LawRegistry, HoldsTheBuiltInLaws) {
  EXPECT_EQ(law_registry().names(),
            (std::vector<std::string>{"computed_torque", "ctsmc", "leg_pid", "robust_nonlinear",
                                      "tsmc_prototype"}));
}

TEST(LawRegistry, UnknownLawListsTheRegisteredOnes) {
  LawRegistry registry;
  registry.add(zero_law("b_law"));
  registry.add(zero_law("a_law"));
  EXPECT_EQ(error_of([&] { registry.find("c_law"); }),
            "unknown control law \"c_law\" (registered: a_law, b_law)");
  EXPECT_EQ(&registry.find("a_law"), &registry.find("a_law"));
}

TEST(LawRegistry, RegisteringANameTwiceIsAnError) {
  LawRegistry registry;
  registry.add(zero_law("a_law"));
  EXPECT_EQ(error_of([&] { registry.add(zero_law("a_law")); }),
            "control law \"a_law\" is registered twice (names must be unique)");
  EXPECT_EQ(registry.names(), std::vector<std::string>{"a_law"});
  // The process's registry refuses a second law of a built-in name alike.
  EXPECT_NE(error_of([] { law_registry().add(zero_law("ctsmc")); }).find("registered twice"),
            std::string::npos);
}

TEST(LawRegistry, ALawNeedsANameAndAReader) {
  LawRegistry registry;
  LawEntry unnamed = zero_law("");
  EXPECT_NE(error_of([&] { registry.add(unnamed); }).find("needs a name"), std::string::npos);
  LawEntry no_reader = zero_law("x");
  no_reader.read = nullptr;
  EXPECT_NE(error_of([&] { registry.add(no_reader); }).find("needs a name and a reader"),
            std::string::npos);
}

TEST(LawRegistry, ListedParametersAreTheKeysTheReaderResolves) {
  for (const std::string& name : law_registry().names()) {
    const LawEntry& law = law_registry().find(name);
    // Some keys are read only with a given form (phi with switching = "boundary_layer"): the
    // listed keys are those read from an empty table or from one choosing that form (a law
    // without the key ignores it here; the study reader rejects unknown keys).
    std::set<std::string> read, listed;
    for (const toml::table& table :
         {toml::table{}, toml::table{{"switching", "boundary_layer"}, {"phi", 0.1}}}) {
      toml::table resolved;
      TomlReader t(table, "test", "controllers." + name, &resolved);
      ASSERT_TRUE(law.read(t, testing::default_model(), name)) << name;
      for (const auto& [key, node] : resolved) read.insert(std::string(key.str()));
    }
    for (const LawParameter& p : law.parameters) {
      EXPECT_TRUE(listed.insert(p.key).second) << name << ": " << p.key << " listed twice";
      EXPECT_FALSE(p.meaning.empty()) << name << ": " << p.key;
    }
    EXPECT_EQ(read, listed) << name;
  }
}

// Every model-based law takes model = "plate" | "full"; another value is an input error that
// names the key and the allowed values.
TEST(LawRegistry, ControlModelIsPlateOrFull) {
  for (const char* name : {"tsmc_prototype", "robust_nonlinear", "ctsmc", "computed_torque"}) {
    const LawEntry& law = law_registry().find(name);
    for (const char* model : {"plate", "full"}) {
      const toml::table table{{"model", model}};
      TomlReader t(table, "test", std::string("controllers.") + name, nullptr);
      EXPECT_TRUE(law.read(t, testing::default_model(), name)) << name << " " << model;
    }
    const toml::table bad{{"model", "legs"}};
    const std::string message = error_of([&] {
      TomlReader t(bad, "test", std::string("controllers.") + name, nullptr);
      law.read(t, testing::default_model(), name);
    });
    EXPECT_NE(message.find("model"), std::string::npos) << message;
    EXPECT_NE(message.find("\"full\""), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace stewartlab
