#pragma once
// A running study's progress on stderr: runs done of planned, runs per second, the time left and
// the failed runs so far. On a terminal a live bar on one line (redrawn with \r a few times a
// second); otherwise (a log file, a pipe) a plain line every few seconds. Failed runs are also
// listed one line each as their trials are written, so that a long run's log shows them.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

namespace stewartlab::cli {

class ProgressDisplay {
 public:
  // `terminal`: draw a live bar (else plain lines every `plain_period`).
  ProgressDisplay(std::ostream& err, bool terminal,
                  std::chrono::duration<double> plain_period = std::chrono::seconds(5));
  ~ProgressDisplay();  // stops drawing; the last state stays on screen
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  // A run finished (any thread): `done` of `total` runs, those of an earlier session included.
  void run_done(bool failed, std::int64_t done, std::int64_t total);
  // A line of its own (a failure, a warning), printed above the bar.
  void say(const std::string& line);
  // Draws the final state and ends the bar's line.
  void finish();

 private:
  void draw_loop();
  std::string status_line() const;  // under mutex_
  void draw(bool final);            // under mutex_

  std::ostream& err_;
  const bool terminal_;
  const std::chrono::duration<double> period_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false, finished_ = false, drawn_ = false;
  std::int64_t done_ = 0, total_ = 0, failed_ = 0;
  std::int64_t first_done_ = -1;  // runs done when this session's first run finished, minus one
  std::thread thread_;
};

}  // namespace stewartlab::cli
