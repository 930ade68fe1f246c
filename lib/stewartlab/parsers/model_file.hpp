#pragma once
// Loading a PlatformModel from a TOML model file (see models/mathworks-stewart.toml for the
// format, documented key by key). Every problem is an InputError naming file, key and rule.
#include <toml++/toml.h>

#include <string>

#include "stewartlab/model/platform_model.hpp"

namespace stewartlab {

PlatformModel load_platform_model(const std::string& path);

// From an already parsed table; `source` names it in messages. With `resolved`, every value
// read is also recorded there (see TomlReader).
PlatformModel platform_model_from_toml(const toml::table& table, const std::string& source,
                                       toml::table* resolved = nullptr);

}  // namespace stewartlab
