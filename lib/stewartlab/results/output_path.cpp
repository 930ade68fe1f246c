#include "stewartlab/results/output_path.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "stewartlab/error.hpp"

namespace stewartlab {

void validate_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("the output path is empty: name a results file (F.h5)");
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError(path + ": is a directory; name a results file inside it (F.h5)");
  }
  const fs::path parent =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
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

void validate_group_names(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    // Longer than a hand-written name may be: a sweep variant's name lists its values
    // (parsers/study_sweep.hpp), with '[', ']', '=', ',' and the '+' of an exponent.
    bool valid = !name.empty() && name.front() != '.' && name.size() <= 255;
    for (char ch : name) {
      const bool allowed = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                           (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' || ch == '.' ||
                           ch == '[' || ch == ']' || ch == '=' || ch == ',' || ch == '+';
      valid = valid && allowed;
    }
    if (!valid) {
      throw InputError("controller name \"" + name +
                       "\" cannot name a results group: use 1 to 255 letters, digits, '_', '-', "
                       "'.' (not first), '[', ']', '=', ',' or '+'");
    }
  }
}

}  // namespace stewartlab
