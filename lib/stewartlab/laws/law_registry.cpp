#include "stewartlab/laws/law_registry.hpp"

#include "stewartlab/error.hpp"
#include "stewartlab/laws/builtin_laws.hpp"

namespace stewartlab {

void LawRegistry::add(LawEntry entry) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (entry.name.empty() || !entry.read) {
    throw InputError("a control law needs a name and a reader (law \"" + entry.name + "\")");
  }
  const std::string name = entry.name;
  if (!entries_.emplace(name, std::move(entry)).second) {
    throw InputError("control law \"" + name + "\" is registered twice (names must be unique)");
  }
}

const LawEntry& LawRegistry::find(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(name);
  if (it != entries_.end()) return it->second;
  std::string known;
  for (const auto& [key, entry] : entries_) known += (known.empty() ? "" : ", ") + key;
  throw InputError("unknown control law \"" + name + "\" (registered: " + known + ")");
}

std::vector<std::string> LawRegistry::names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [key, entry] : entries_) out.push_back(key);
  return out;
}

LawRegistry& law_registry() {
  // Built on first use, so that outside laws' static LawRegistrars (whose order against this
  // file's statics is unspecified) always find the built-in laws in it.
  static LawRegistry registry;
  static const bool built_in_added = [] {
    for (LawEntry (*entry)() :
         {tsmc_prototype_law, robust_nonlinear_law, ctsmc_law, leg_pid_law, computed_torque_law}) {
      registry.add(entry());
    }
    return true;
  }();
  (void)built_in_added;
  return registry;
}

}  // namespace stewartlab
