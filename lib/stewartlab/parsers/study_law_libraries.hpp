#pragma once
// A study's law libraries (laws/law_libraries.hpp): the study file's `plugins` and
// `python_laws` lists (paths relative to the file that writes them, made absolute by the
// parser) joined by the command line's --plugin and --python-law, loaded before the controllers
// are read, and recorded in the resolved configuration: the lists in [study] (so that a
// resolved study, the report's replay, loads them again) and each file's record in a table
// [law_libraries."PATH"] (kind, sha256, laws), which --resume and merge compare.
#include <toml++/toml.h>

#include <string>
#include <vector>

#include "stewartlab/laws/law_libraries.hpp"

namespace stewartlab {

// The study keys of the two kinds.
constexpr const char* kPluginsKey = "plugins";
constexpr const char* kPythonLawsKey = "python_laws";

// Adds `plugins` and `python_laws` (given on the command line: made absolute against the
// working directory) to the study table's lists, each file once, and loads every file of them.
// `path`: the study file, for messages.
std::vector<LawLibrary> load_study_law_libraries(toml::table& study, const std::string& path,
                                                 const std::vector<std::string>& plugins,
                                                 const std::vector<std::string>& python_laws);

// The [law_libraries] table of the resolved configuration; empty without libraries (then the
// configuration has none, as before libraries existed).
toml::table law_libraries_config(const std::vector<LawLibrary>& libraries);

}  // namespace stewartlab
