#include "stewartlab/results/writer_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "stewartlab/error.hpp"
#include "stewartlab/results/file_kind.hpp"

namespace stewartlab {
namespace {

std::string holder_of(int fd) {
  char text[256] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  std::string holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : "";
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) holder.pop_back();
  return holder.empty() ? "an unknown process" : holder;
}

}  // namespace

std::string WriterLock::path_for(const std::string& results_path) { return results_path + ".lock"; }

WriterLock WriterLock::acquire(const std::string& results_path) {
  const std::string path = path_for(results_path);
  // A lock file unlinked by its previous holder between our open and flock is not the lock any
  // more: try again on the file now at `path`.
  require_regular_file(path, "the writer's lock file is one");
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Not through a symbolic link: the lock file is removed and written, never what it names.
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) {
      throw InputError(path + ": cannot create the writer's lock file: " + std::strerror(errno));
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = holder_of(fd);
      close(fd);
      if (err == EWOULDBLOCK) {
        throw InputError(results_path + " is being written by " + holder + " (lock file " + path +
                         "); wait for it to end or stop it first");
      }
      throw InputError(path + ": cannot lock: " + std::strerror(err));
    }
    struct stat held {
    }, current{};
    if (fstat(fd, &held) == 0 && stat(path.c_str(), &current) == 0 &&
        held.st_ino == current.st_ino && held.st_dev == current.st_dev) {
      char host[256] = {};
      gethostname(host, sizeof host - 1);
      const std::string me =
          "process " + std::to_string(getpid()) + " on host " + std::string(host) + "\n";
      if (ftruncate(fd, 0) != 0 || pwrite(fd, me.data(), me.size(), 0) < 0) {
        const int err = errno;
        close(fd);
        throw std::runtime_error(path + ": writing the lock file failed: " + std::strerror(err));
      }
      return WriterLock(fd, path);
    }
    close(fd);
  }
  throw std::runtime_error(path + ": the lock file keeps being replaced; giving up");
}

WriterLock::WriterLock(WriterLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), path_(std::move(other.path_)) {}

WriterLock& WriterLock::operator=(WriterLock&& other) noexcept {
  std::swap(fd_, other.fd_);
  std::swap(path_, other.path_);
  return *this;
}

WriterLock::~WriterLock() {
  if (fd_ < 0) return;
  unlink(path_.c_str());  // while still holding it: see acquire
  close(fd_);
}

}  // namespace stewartlab
