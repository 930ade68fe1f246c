#pragma once
// Control laws from files outside the program, loaded at run time: C++ plugins (shared
// libraries, law_plugin.hpp) and Python files (which call stewartlab.register_law; loaded by a
// program that embeds Python, the stewartlab command). A study names them (`plugins`,
// `python_laws`, io/study_law_libraries.hpp); each file is loaded once per process, and its
// record (kind, path, content hash, the laws it registered) goes into the results file's
// configuration, so that --resume and merge refuse a file whose libraries changed.
#include <functional>
#include <string>
#include <vector>

namespace stewartlab {

enum class LawLibraryKind { plugin, python };

struct LawLibrary {
  LawLibraryKind kind = LawLibraryKind::plugin;
  std::string path;               // absolute
  std::string sha256;             // of the file's bytes, hex
  std::vector<std::string> laws;  // the names it registered, sorted
};

// "plugin" or "python".
const char* law_library_kind_name(LawLibraryKind kind);

// Loads the file at `path` (absolute) into the law registry unless this process already has
// (then its first record is returned). Throws InputError naming the file: missing, not loadable,
// not a plugin (no entry point), built for another stewartlab (ABI stamp), registering no law
// or a name already registered, or (Python) raising while imported.
LawLibrary load_law_library(LawLibraryKind kind, const std::string& path);

// How this program loads a Python law file (the stewartlab command embeds an interpreter);
// without one, a Python law file is refused. The laws it registered are read from the registry.
void set_python_law_loader(std::function<void(const std::string& path)> loader);

// The SHA-256 of a file's bytes, lower-case hex; InputError if it cannot be read.
std::string file_sha256(const std::string& path);

}  // namespace stewartlab
