#include "stewartlab/results/output_path.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

#include "stewartlab/error.hpp"
#include "stewartlab/results/file_kind.hpp"

namespace stewartlab {

std::string resolve_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path resolved(path);
  std::error_code ec;
  // 40 links at most, as the kernel follows (ELOOP): a loop is left to the checks to refuse.
  for (int hops = 0; hops < 40 && fs::is_symlink(resolved, ec); ++hops) {
    const fs::path target = fs::read_symlink(resolved, ec);
    if (ec) break;
    resolved = target.is_absolute() ? target : (resolved.parent_path() / target).lexically_normal();
  }
  return resolved.string();
}

void validate_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("the output path is empty: name a results file (F.h5)");
  // The writer's longest name beside the file must fit the system's limits too.
  const std::size_t suffix = std::strlen(kLongestOutputSuffix);
  if (path.size() + suffix >= PATH_MAX) {
    throw InputError(path.substr(0, 60) + "...: the path is " + std::to_string(path.size()) +
                     " bytes long; at most " + std::to_string(PATH_MAX - 1 - suffix));
  }
  const fs::path parent =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  const long name_max = pathconf(parent.c_str(), _PC_NAME_MAX);
  const std::size_t longest = name_max > 0 ? static_cast<std::size_t>(name_max) : NAME_MAX;
  const std::string name = fs::path(path).filename().string();
  if (name.size() + suffix > longest) {
    throw InputError(path + ": the file name is " + std::to_string(name.size()) +
                     " bytes long; at most " + std::to_string(longest - suffix) +
                     " here (the file system allows " + std::to_string(longest) +
                     ", and the writer adds \"" + kLongestOutputSuffix + "\" beside it)");
  }
  std::error_code ec;
  const std::string kind = special_file_kind(path);
  if (kind == "a directory") {
    throw InputError(path + ": is a directory; name a results file inside it (F.h5)");
  }
  if (!kind.empty()) {
    throw InputError(path + ": is " + kind +
                     ", not a results file: a results file is written only as a regular file "
                     "(this one is never replaced); name a file F.h5");
  }
  struct stat info {};
  if (stat(path.c_str(), &info) == 0 && info.st_nlink > 1) {
    throw InputError(path + ": the file has " + std::to_string(info.st_nlink) +
                     " names (hard links): a writer replaces it under one name only, which would "
                     "split them; remove the other names or write a copy");
  }
  if (!fs::exists(parent, ec)) {
    throw InputError(path + ": directory " + parent.string() + " does not exist");
  }
  if (!fs::is_directory(parent, ec)) {
    throw InputError(path + ": " + parent.string() + " is not a directory");
  }
  if (access(parent.c_str(), W_OK | X_OK) != 0) {
    throw InputError(path + ": cannot write in directory " + parent.string() + ": " +
                     std::strerror(errno));
  }
}

void validate_not_an_input(const std::string& out, const std::vector<std::string>& inputs) {
  struct stat written {};
  if (stat(out.c_str(), &written) != 0) return;  // a new file is no input
  for (const std::string& input : inputs) {
    struct stat read {};
    if (stat(input.c_str(), &read) == 0 && read.st_dev == written.st_dev &&
        read.st_ino == written.st_ino) {
      throw InputError(out + ": is " + input +
                       ", which this study reads: name another results file (F.h5)");
    }
  }
}

}  // namespace stewartlab
