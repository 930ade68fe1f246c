#pragma once
// One writer per results file: an flock()ed lock file beside it, "F.h5.lock", holding the
// writer's process id and host. The kernel releases an flock when its process dies, so a lock
// file left by a killed writer is stale and simply taken over; a live writer's lock makes a
// second study, a --resume or an --overwrite of the same file refuse, naming that process.
// The lock is keyed on the file's name, so its callers give the name a writer writes under:
// ResultsFile follows a final symbolic link first and refuses a file with other names (hard
// links, output_path.hpp), so that every way to reach one file meets this one lock.
#include <string>

namespace stewartlab {

class WriterLock {
 public:
  // Throws InputError naming the holder when another process writes `results_path`.
  static WriterLock acquire(const std::string& results_path);

  WriterLock(WriterLock&& other) noexcept;
  WriterLock& operator=(WriterLock&& other) noexcept;
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;
  ~WriterLock();  // removes the lock file and releases the lock

  // The lock file's path for a results file.
  static std::string path_for(const std::string& results_path);

 private:
  WriterLock(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::string path_;
};

}  // namespace stewartlab
