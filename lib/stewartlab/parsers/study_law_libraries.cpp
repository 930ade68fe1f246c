#include "stewartlab/parsers/study_law_libraries.hpp"

#include <algorithm>
#include <filesystem>

#include "stewartlab/config/toml_reader.hpp"

namespace stewartlab {

namespace {

std::vector<LawLibrary> load_kind(toml::table& study, const std::string& path, const char* key,
                                  LawLibraryKind kind, const std::vector<std::string>& given) {
  std::vector<std::string> files = TomlReader(study, path).strings_if_given(key);
  for (const std::string& file : given) {
    files.push_back(std::filesystem::absolute(file).lexically_normal().string());
  }
  std::vector<std::string> unique;
  for (const std::string& file : files) {
    if (std::find(unique.begin(), unique.end(), file) == unique.end()) unique.push_back(file);
  }
  if (unique.empty()) return {};
  toml::array list;
  for (const std::string& file : unique) list.push_back(file);
  study.insert_or_assign(key, std::move(list));
  std::vector<LawLibrary> libraries;
  for (const std::string& file : unique) libraries.push_back(load_law_library(kind, file));
  return libraries;
}

}  // namespace

std::vector<LawLibrary> load_study_law_libraries(toml::table& study, const std::string& path,
                                                 const std::vector<std::string>& plugins,
                                                 const std::vector<std::string>& python_laws) {
  std::vector<LawLibrary> libraries =
      load_kind(study, path, kPluginsKey, LawLibraryKind::plugin, plugins);
  for (LawLibrary& library :
       load_kind(study, path, kPythonLawsKey, LawLibraryKind::python, python_laws)) {
    libraries.push_back(std::move(library));
  }
  return libraries;
}

toml::table law_libraries_config(const std::vector<LawLibrary>& libraries) {
  toml::table table;
  for (const LawLibrary& library : libraries) {
    toml::array laws;
    for (const std::string& law : library.laws) laws.push_back(law);
    table.insert_or_assign(library.path, toml::table{{"kind", law_library_kind_name(library.kind)},
                                                     {"sha256", library.sha256},
                                                     {"laws", std::move(laws)}});
  }
  return table;
}

}  // namespace stewartlab
