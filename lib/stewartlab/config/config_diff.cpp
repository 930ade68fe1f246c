#include "stewartlab/config/config_diff.hpp"

#include <toml++/toml.h>

#include <optional>
#include <sstream>

namespace stewartlab {
namespace {

std::string leaf_text(const toml::node& node) {
  std::ostringstream out;
  out << toml::node_view<const toml::node>(&node);
  return out.str();
}

void collect(const toml::table& a, const toml::table& b, const std::string& prefix,
             std::vector<std::string>& out) {
  for (const auto& [key, node] : a) {
    const std::string name = prefix + std::string(key.str());
    const toml::node* other = b.get(key.str());
    if (!other) {
      out.push_back(name);
    } else if (node.is_table() && other->is_table()) {
      collect(*node.as_table(), *other->as_table(), name + ".", out);
    } else if (node.type() != other->type() || leaf_text(node) != leaf_text(*other)) {
      out.push_back(name);
    }
  }
  for (const auto& [key, node] : b) {
    if (!a.contains(key.str())) out.push_back(prefix + std::string(key.str()));
  }
}

}  // namespace

std::vector<std::string> config_differences(const std::string& a, const std::string& b) {
  std::vector<std::string> out;
  try {
    collect(toml::parse(a), toml::parse(b), "", out);
  } catch (const toml::parse_error&) {
    if (a != b) out.push_back("(the configuration is not TOML)");
  }
  return out;
}

namespace {

// Only study.trials differs: the planned counts, and the sampling design.
struct TrialCounts {
  std::int64_t stored = 0, wanted = 0;
  std::string sampling;
};

std::optional<TrialCounts> only_trials_differ(const std::string& stored,
                                              const std::string& wanted) {
  if (config_differences(stored, wanted) != std::vector<std::string>{"study.trials"}) {
    return std::nullopt;
  }
  const toml::table a = toml::parse(stored), b = toml::parse(wanted);
  TrialCounts counts;
  counts.stored = a["study"]["trials"].value_or(std::int64_t{0});
  counts.wanted = b["study"]["trials"].value_or(std::int64_t{0});
  counts.sampling = a["study"]["uncertainty"]["sampling"].value_or(std::string("random"));
  return counts;
}

}  // namespace

bool grows_study(const std::string& stored, const std::string& wanted) {
  const auto counts = only_trials_differ(stored, wanted);
  return counts && counts->wanted > counts->stored && counts->sampling != "latin_hypercube";
}

std::string resume_refusal(const std::string& path, const std::string& stored,
                           const std::string& wanted, std::int64_t trials_in_file,
                           OptionSpelling spelling) {
  const std::string resume = flag_text(spelling, "resume"), out = option_text(spelling, "out"),
                    overwrite = flag_text(spelling, "overwrite");
  std::string keys;
  for (const std::string& key : config_differences(stored, wanted)) {
    keys += (keys.empty() ? "" : ", ") + key;
  }
  if (const auto counts = only_trials_differ(stored, wanted)) {
    const std::string from = std::to_string(counts->stored), to = std::to_string(counts->wanted);
    if (counts->wanted < counts->stored) {
      return path + " plans " + from + " trials: " + resume + " adds trials (" +
             option_text(spelling, "trials", to) +
             " would drop some); write the smaller study to another " + out;
    }
    return path + " plans " + from +
           " trials of a Latin hypercube (uncertainty.sampling), whose strata depend on the "
           "planned count: its trials would move, so it cannot grow to " +
           to + "; run the " + to + " trials into another " + out +
           " (\"random\" and \"sobol\" studies grow)";
  }
  std::string msg = path +
                    " was written by a different study configuration (differing keys: " + keys +
                    "): " + resume + " needs the same study, model and options; ";
  if (trials_in_file == 0) return msg + "use " + overwrite + " to start again";
  return msg + "write to another " + out + " (" + overwrite + " would delete the " +
         std::to_string(trials_in_file) + " trial(s) it holds)";
}

}  // namespace stewartlab
