#include "progress_display.hpp"

#include <cmath>
#include <cstdio>

namespace stewartlab::cli {
namespace {

constexpr auto kTerminalPeriod = std::chrono::milliseconds(250);
constexpr int kBarWidth = 24;

// "42 s", "3m05s", "2h07m".
std::string duration_text(double seconds) {
  char text[32];
  if (seconds < 59.5) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < 3600.0) {
    const long s = std::lround(seconds);
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60.0);
    std::snprintf(text, sizeof text, "%ldh%02ldm", m / 60, m % 60);
  }
  return text;
}

}  // namespace

ProgressDisplay::ProgressDisplay(std::ostream& err, bool terminal,
                                 std::chrono::duration<double> plain_period)
    : err_(err),
      terminal_(terminal),
      period_(terminal ? std::chrono::duration<double>(kTerminalPeriod) : plain_period) {
  thread_ = std::thread([this] { draw_loop(); });
}

ProgressDisplay::~ProgressDisplay() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void ProgressDisplay::run_done(bool failed, std::int64_t done, std::int64_t total) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (first_done_ < 0) first_done_ = done - 1;
  done_ = done;
  total_ = total;
  failed_ += failed;
}

void ProgressDisplay::say(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (terminal_ && drawn_) err_ << "\r\033[K";  // the bar is drawn again below the line
  err_ << line << "\n";
  if (terminal_ && drawn_) draw(false);
  err_.flush();
}

void ProgressDisplay::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (total_ > 0) draw(true);
}

void ProgressDisplay::draw_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, period_);
    if (!stopping_ && !finished_ && total_ > 0) draw(false);
  }
}

std::string ProgressDisplay::status_line() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? double(done_ - first_done_) / elapsed : 0.0;
  const double left = rate > 0.0 ? double(total_ - done_) / rate : NAN;
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "%lld/%lld runs (%.0f%%), %.1f runs/s, ETA %s, %lld failed",
                static_cast<long long>(done_), static_cast<long long>(total_),
                100.0 * double(done_) / double(total_), rate,
                std::isnan(left) ? "-" : duration_text(left).c_str(),
                static_cast<long long>(failed_));
  return std::string(numbers) + ", " + duration_text(elapsed) + " elapsed";
}

void ProgressDisplay::draw(bool final) {
  if (terminal_) {
    const int filled = static_cast<int>(kBarWidth * done_ / total_);
    err_ << "\r[" << std::string(filled, '#') << std::string(kBarWidth - filled, ' ') << "] "
         << status_line() << "\033[K";
    if (final) err_ << "\n";
  } else {
    err_ << "progress: " << status_line() << "\n";
  }
  err_.flush();
  drawn_ = true;
}

}  // namespace stewartlab::cli
