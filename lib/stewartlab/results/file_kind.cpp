#include "stewartlab/results/file_kind.hpp"

#include <sys/stat.h>

#include "stewartlab/error.hpp"

namespace stewartlab {

std::string special_file_kind(const std::string& path) {
  struct stat info {};
  if (stat(path.c_str(), &info) != 0 || S_ISREG(info.st_mode)) return "";
  if (S_ISDIR(info.st_mode)) return "a directory";
  if (S_ISFIFO(info.st_mode)) return "a FIFO";
  if (S_ISCHR(info.st_mode)) return "a character device";
  if (S_ISBLK(info.st_mode)) return "a block device";
  if (S_ISSOCK(info.st_mode)) return "a socket";
  return "not a regular file";
}

void require_regular_file(const std::string& path, const std::string& what) {
  const std::string kind = special_file_kind(path);
  if (!kind.empty()) throw InputError(path + ": is " + kind + ", not a regular file (" + what + ")");
}

}  // namespace stewartlab
