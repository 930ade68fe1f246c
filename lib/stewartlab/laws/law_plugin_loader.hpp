#pragma once
// Loading one C++ law plugin (law_plugin.hpp) into the law registry: dlopen, the entry point,
// the ABI stamp, then its laws. For law_libraries.cpp, which records what it registered.
#include <string>
#include <vector>

namespace stewartlab {

// Returns the names of the laws the plugin at `path` registered. Throws InputError naming the
// file on every refusal (see load_law_library); nothing is registered then.
std::vector<std::string> load_law_plugin(const std::string& path);

}  // namespace stewartlab
