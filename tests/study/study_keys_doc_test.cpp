// docs/reference/study-file.md documents every key the study reader accepts: every key recorded in
// the resolved configuration of studies that between them take every branch (the paper study with
// its five laws, a point-to-point reference, the boundary-layer and literal switching, a payload
// and uncertainty ranges) appears in the document, a law's keys in that law's section of
// docs/reference/laws.md.
#include <gtest/gtest.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "stewartlab/parsers/study_file.hpp"

namespace stewartlab {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The text of the section whose heading holds `heading`, up to the next heading of any level.
std::string section(const std::string& doc, const std::string& heading) {
  const auto at = doc.find(heading);
  if (at == std::string::npos) return "";
  const auto end = doc.find("\n#", at);
  return doc.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

// Every key path under `table` that holds a value (dotted), with the law of a controller's keys.
void collect(const toml::table& table, const std::string& prefix, const std::string& law,
             std::set<std::pair<std::string, std::string>>& keys) {
  for (const auto& [key, node] : table) {
    const std::string name = std::string(key.str());
    if (prefix.empty() && name == "sweep") {  // its keys are other keys' paths
      keys.insert({"[sweep]", ""});
    } else if (const auto* sub = node.as_table()) {
      const std::string inner_law = prefix == "controllers." ? (*sub)["law"].value_or(name) : law;
      collect(*sub, prefix + name + ".", inner_law, keys);
    } else {
      keys.insert({law.empty() ? prefix + name : name, law});
    }
  }
}

TEST(StudyKeysDoc, EveryKeyTheReaderAcceptsIsDocumented) {
  const std::string doc = read(STEWARTLAB_SOURCE_DIR "/docs/reference/study-file.md");
  const std::string laws_doc = read(STEWARTLAB_SOURCE_DIR "/docs/reference/laws.md");
  ASSERT_FALSE(doc.empty());
  ASSERT_FALSE(laws_doc.empty());
  const std::string child =
      STEWARTLAB_SOURCE_DIR "/studies/.test-keys-" + std::to_string(getpid()) + ".toml";
  std::ofstream(child)
      << "extends = \"paper.toml\"\nname = \"keys\"\n"
      << "[trajectory]\ntype = \"point_to_point\"\n"
      << "[plant.payload]\nmass = 10.0\n"
      << "[plant]\nforce_limit = 50000.0\ncontrol_delay = 1\n"
      << "[uncertainty]\nfriction_coeff = [900.0, 1100.0]\n"
      << "friction_hat_scale = [0.8, 1.2]\ncontrol_delay = [0, 2]\npose_noise_scale = [0.5, 2]\n"
      << "[controllers.bl]\nlaw = \"tsmc_prototype\"\n"
      << "switching = \"boundary_layer\"\nphi = 0.05\n"
      << "[controllers.lit]\nlaw = \"robust_nonlinear\"\nswitching = \"literal\"\n"
      << "[sweep]\n\"controllers.bl.k1\" = [4000.0, 5000.0]\n";
  std::set<std::pair<std::string, std::string>> keys;
  for (const std::string& path :
       {std::string(STEWARTLAB_SOURCE_DIR "/studies/paper.toml"), child}) {
    const toml::table config = toml::parse(load_study(path).spec.resolved_config);
    collect(*config["study"].as_table(), "", "", keys);
  }
  std::filesystem::remove(child);
  ASSERT_GT(keys.size(), 60u);
  for (const auto& [key, law] : keys) {
    // A controller's `law`, `warnings` and a sweep variant's attributes (written by the loader,
    // not read) belong to every law.
    if (law.empty() || key == "law" || key == "warnings" || key == "base_controller" ||
        key == "sweep_keys" || key == "sweep_values") {
      const std::string quoted = key.front() == '[' ? key : "`" + key + "`";
      EXPECT_NE(doc.find(quoted), std::string::npos) << key << " is not documented";
    } else {
      EXPECT_NE(section(laws_doc, "## Law `" + law + "`").find("`" + key + "`"), std::string::npos)
          << key << " of law " << law << " is not in its section";
    }
  }
  // Keys that never reach the resolved configuration.
  for (const char* key : {"`extends`", "`replace`", "`warnings`"}) {
    EXPECT_NE(doc.find(key), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace stewartlab
