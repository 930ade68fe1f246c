#include "stewartlab/laws/law_libraries.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>

#include "stewartlab/error.hpp"
#include "stewartlab/laws/law_plugin_loader.hpp"
#include "stewartlab/laws/law_registry.hpp"

namespace stewartlab {

namespace {

struct LoadedLibraries {
  std::recursive_mutex mutex;  // a Python law file may itself load a study
  std::map<std::string, LawLibrary> by_path;
  std::function<void(const std::string&)> python_loader;
};

LoadedLibraries& loaded() {
  static LoadedLibraries libraries;
  return libraries;
}

// The laws a Python file registered: the registry's names after its import less those before.
std::vector<std::string> load_python_laws(const std::function<void(const std::string&)>& loader,
                                          const std::string& path) {
  if (!loader) {
    throw InputError("Python law file " + path +
                     ": this program cannot load Python law files (it embeds no Python "
                     "interpreter)");
  }
  const std::vector<std::string> before = law_registry().names();
  loader(path);
  std::vector<std::string> added;
  for (const std::string& name : law_registry().names()) {
    if (!std::binary_search(before.begin(), before.end(), name)) added.push_back(name);
  }
  if (added.empty()) {
    throw InputError("Python law file " + path +
                     ": registers no law (it must call stewartlab.register_law when imported)");
  }
  return added;
}

}  // namespace

const char* law_library_kind_name(LawLibraryKind kind) {
  return kind == LawLibraryKind::plugin ? "plugin" : "python";
}

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read");
  const std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> context(EVP_MD_CTX_new(),
                                                                   EVP_MD_CTX_free);
  if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256 (OpenSSL) is not available");
  }
  std::array<char, 1 << 16> buffer;
  while (in) {
    in.read(buffer.data(), buffer.size());
    EVP_DigestUpdate(context.get(), buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(path + ": reading it failed");
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int size = 0;
  EVP_DigestFinal_ex(context.get(), digest.data(), &size);
  static const char kHex[] = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < size; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 0xF];
  }
  return hex;
}

void set_python_law_loader(std::function<void(const std::string& path)> loader) {
  std::lock_guard<std::recursive_mutex> lock(loaded().mutex);
  loaded().python_loader = std::move(loader);
}

LawLibrary load_law_library(LawLibraryKind kind, const std::string& path) {
  LoadedLibraries& libraries = loaded();
  // Held while loading: a second load of the same file waits for the first's record.
  std::lock_guard<std::recursive_mutex> lock(libraries.mutex);
  const auto found = libraries.by_path.find(path);
  if (found != libraries.by_path.end()) {
    if (found->second.kind != kind) {
      throw InputError(path + ": named both as a law plugin and as a Python law file");
    }
    return found->second;
  }
  const char* what = kind == LawLibraryKind::plugin ? "law plugin " : "Python law file ";
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(what + path + ": no such file");
  }
  LawLibrary library;
  library.kind = kind;
  library.path = path;
  // Hashed before loading: the record names the bytes that were loaded.
  library.sha256 = file_sha256(path);
  library.laws = kind == LawLibraryKind::plugin ? load_law_plugin(path)
                                                : load_python_laws(libraries.python_loader, path);
  return libraries.by_path.emplace(path, std::move(library)).first->second;
}

}  // namespace stewartlab
