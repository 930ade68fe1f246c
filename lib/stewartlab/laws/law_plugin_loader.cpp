#include "stewartlab/laws/law_plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <exception>

#include "stewartlab/error.hpp"
#include "stewartlab/laws/law_plugin.hpp"

namespace stewartlab {

std::vector<std::string> load_law_plugin(const std::string& path) {
  const std::string where = "law plugin " + path;
  // RTLD_NOW: a symbol the plugin needs and this program lacks is an error here, not a crash at
  // its first call. The library is never closed: its laws' code must outlive every run, and a
  // refused plugin's static destructors are not to be trusted either.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw InputError(where + ": cannot be loaded: " + dlerror());
  dlerror();
  void* symbol = dlsym(handle, STEWARTLAB_LAW_PLUGIN_ENTRY);
  if (!symbol) {
    throw InputError(where + ": not a stewartlab law plugin: it exports no " +
                     STEWARTLAB_LAW_PLUGIN_ENTRY +
                     " (declare its laws with STEWARTLAB_LAW_PLUGIN, "
                     "stewartlab/laws/law_plugin.hpp, and build it with "
                     "stewartlab_add_law_plugin)");
  }
  const auto entry = reinterpret_cast<const StewartlabLawPlugin* (*)()>(symbol);
  const StewartlabLawPlugin* plugin = entry();
  const char* stamp = plugin && plugin->abi ? plugin->abi : "(none)";
  if (std::strcmp(stamp, STEWARTLAB_LAW_PLUGIN_ABI) != 0) {
    throw InputError(where + ": built for another stewartlab: its ABI stamp is \"" + stamp +
                     "\", this program's \"" + STEWARTLAB_LAW_PLUGIN_ABI +
                     "\"; rebuild the plugin against this installation");
  }
  std::vector<LawEntry> laws;
  try {
    laws = plugin->laws();
  } catch (const std::exception& err) {
    throw InputError(where + ": listing its laws failed: " + err.what());
  }
  if (laws.empty()) throw InputError(where + ": registers no law");
  // Every name is checked before any is added, so that a refused plugin registers nothing.
  const std::vector<std::string> known = law_registry().names();
  std::vector<std::string> names;
  for (const LawEntry& law : laws) {
    const bool clash = std::find(known.begin(), known.end(), law.name) != known.end() ||
                       std::find(names.begin(), names.end(), law.name) != names.end();
    if (clash) {
      throw InputError(where + ": control law \"" + law.name +
                       "\" is already registered (a built-in law, an earlier plugin or Python "
                       "law, or this plugin twice): law names must be unique");
    }
    names.push_back(law.name);
  }
  for (LawEntry& law : laws) law_registry().add(std::move(law));
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace stewartlab
