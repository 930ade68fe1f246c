// `stewartlab laws [NAME...]`: the registered control laws, each with its parameters, their
// defaults (for the model given: leg_pid's preload depends on it) and units.
#include <algorithm>
#include <array>
#include <charconv>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "stewartlab/parsers/model_file.hpp"
#include "stewartlab/laws/law_registry.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {
namespace {

// The law's defaults: what its reader resolves for an empty table.
toml::table law_defaults(const LawEntry& law, const PlatformModel& model) {
  const toml::table empty;
  toml::table resolved;
  TomlReader table(empty, "(defaults)", "controllers." + law.name, &resolved);
  law.read(table, model, "the defaults of law \"" + law.name + "\"");
  return resolved;
}

// The shortest text that reads back as `v`.
std::string number_text(double v) {
  std::array<char, 32> buffer;
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v).ptr;
  return std::string(buffer.data(), end);
}

// A default as a study file would write it: six equal numbers as the one number they may be
// given as.
std::string default_text(const toml::node* node) {
  if (!node) return "(none)";
  if (const auto* text = node->as_string()) return "\"" + text->get() + "\"";
  if (const auto* array = node->as_array()) {
    std::vector<std::string> items;
    for (const toml::node& item : *array) items.push_back(default_text(&item));
    if (std::all_of(items.begin(), items.end(), [&](const auto& i) { return i == items[0]; }) &&
        items.size() == 6) {
      return items[0];
    }
    std::string out = "[";
    for (const std::string& item : items) out += (out.size() > 1 ? ", " : "") + item;
    return out + "]";
  }
  if (auto number = node->value<double>()) return number_text(*number);
  std::ostringstream text;
  node->visit([&](const auto& n) { text << n; });
  return text.str();
}

void print_law(std::ostream& out, const LawEntry& law, const PlatformModel& model) {
  const toml::table defaults = law_defaults(law, model);
  out << law.name << ": " << law.summary << "\n";
  for (const LawParameter& p : law.parameters) {
    out << "  " << std::left << std::setw(14) << p.key << std::setw(22)
        << default_text(defaults.get(p.key)) + " " << std::setw(15) << p.unit + " " << p.meaning
        << "\n";
  }
}

}  // namespace

int laws_command(const std::vector<std::string>& args) {
  return run_guarded("laws", [&] {
    po::options_description options("options");
    // clang-format off
    options.add_options()
        ("law", po::value<std::vector<std::string>>(), "laws to list (default: all)")
        ("model", po::value<std::string>()->default_value(STEWARTLAB_DEFAULT_MODEL),
         "model file, for defaults that depend on the model");
    // clang-format on
    po::positional_options_description positional;
    positional.add("law", -1);
    po::variables_map vm;
    if (parse_options("laws [NAME...]",
                      "The control laws a study can name ([controllers.X] law = \"NAME\"), with "
                      "their parameters: key, default, unit, meaning.",
                      options, args, vm, &positional)) {
      return kExitOk;
    }
    const PlatformModel model = load_platform_model(vm["model"].as<std::string>());
    const LawRegistry& registry = law_registry();
    const std::vector<std::string> names =
        vm.count("law") ? vm["law"].as<std::vector<std::string>>() : registry.names();
    std::vector<const LawEntry*> laws;
    for (const std::string& name : names) laws.push_back(&registry.find(name));
    std::cout << "units are the translation axes' (rotation axes: rad for m, N m for N)\n";
    for (const LawEntry* law : laws) {
      std::cout << "\n";
      print_law(std::cout, *law, model);
    }
    return kExitOk;
  });
}

}  // namespace stewartlab::cli
