#include "study_output.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "cli_support.hpp"
#include "crosscheck_output.hpp"
#include "progress_display.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/runner/worker_threads.hpp"
#include "study_summary.hpp"

namespace stewartlab::cli {
namespace {

std::atomic<bool> g_stop{false}, g_abort{false};

// Failed runs listed on stderr one by one while a study runs; the rest are counted.
constexpr std::int64_t kFailuresListedLive = 20;

// The first signal stops, the second aborts the running trials, a third ends the process.
extern "C" void on_stop_signal(int signal) {
  if (!g_stop.exchange(true)) return;
  g_abort.store(true);
  std::signal(signal, SIG_DFL);
}

}  // namespace

const std::atomic<bool>& install_stop_signals() {
  // SIGUSR1 too: `mpirun` does not pass SIGINT or SIGTERM on to its ranks (it ends them, and
  // exits 1 itself), but it forwards SIGUSR1, after which it exits with rank 0's 130.
  for (int signal : {SIGINT, SIGTERM, SIGUSR1}) std::signal(signal, on_stop_signal);
  return g_stop;
}

void install_stop_handler(StudyOptions& options) {
  options.stop = &install_stop_signals();
  options.abort = &g_abort;
}

namespace {

// A running study's progress on stderr: lines of their own (warnings, a stop, failed runs),
// above the bar when there is one.
class ProgressReporter final : public StudyObserver {
 public:
  ProgressReporter(const LoadedStudy& study, ProgressStyle style, double stop_wait)
      : study_(study), style_(style), stop_wait_(stop_wait) {
    if (style == ProgressStyle::automatic) {
      display_ = std::make_unique<ProgressDisplay>(std::cerr, isatty(STDERR_FILENO) == 1);
    }
  }

  void say(const std::string& text) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (display_) {
        display_->say(line);
      } else {
        std::cerr << line << "\n";
      }
    }
  }

  // Ends the bar's line (before the summary or an error message).
  void finish() {
    if (display_) display_->finish();
  }

  void stopping(const std::vector<std::int64_t>& running) override {
    std::ostringstream msg;
    msg << "stopping: waiting at most " << stop_wait_ << " s for " << running.size()
        << " running trial(s)";
    if (!running.empty()) {
      msg << " (" << running.front();
      if (running.size() > 1) msg << ".." << running.back();
      msg << ")";
    }
    msg << " to finish; a second signal abandons them at once (finished trials stay in the "
           "file)";
    say(msg.str());
  }

  void thread_shortage(int created, int wanted, const std::string& why) override {
    say("warning: only " + std::to_string(created) + " of " + std::to_string(wanted) +
        " worker threads could be started (" + why + "); running with " +
        std::to_string(created));
  }

  void repaired(const std::string& how) override { say("repaired: " + how); }

  void run_done(const RunResult& run, std::int64_t done, std::int64_t total) override {
    if (display_) display_->run_done(run.status != RunStatus::ok, done, total);
  }

  void trial_written(const TrialOutcome& t, std::int64_t done, std::int64_t total) override {
    if (style_ == ProgressStyle::trial_lines) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      std::cerr << "[" << done << "/" << total << "] trial " << t.id << ":";
      for (std::size_t c = 0; c < t.runs.size(); ++c) {
        std::cerr << " " << study_.spec.controllers[c].name << " "
                  << run_status_name(t.runs[c].result.status);
      }
      std::cerr << std::fixed << std::setprecision(1) << "  (" << elapsed << " s elapsed)\n"
                << std::defaultfloat;
    } else if (display_) {
      for (std::size_t c = 0; c < t.runs.size(); ++c) {
        if (t.runs[c].result.status == RunStatus::ok) continue;
        if (++failures_listed_ > kFailuresListedLive) continue;
        say("failed: trial " + std::to_string(t.id) + ", " + study_.spec.controllers[c].name +
            ": " + run_status_name(t.runs[c].result.status) + ": " + t.runs[c].result.message);
        if (failures_listed_ == kFailuresListedLive) {
          say("(further failed runs are counted in the progress line; the summary lists the "
              "first ten)");
        }
      }
    }
    std::ostringstream warnings;
    warn_crosscheck(warnings, study_.spec, t);
    say(warnings.str());
  }

 private:
  const LoadedStudy& study_;
  const ProgressStyle style_;
  const double stop_wait_;
  std::unique_ptr<ProgressDisplay> display_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::int64_t failures_listed_ = 0;
};

}  // namespace

StudyReport run_study_with_progress(const LoadedStudy& study, StudyOptions options,
                                    ProgressStyle style) {
  for (const std::string& warning : study.spec.warnings)
    std::cerr << "warning: " << warning << "\n";
  const std::string serial = controller_holding_one_thread(
      study.spec, options.threads, static_cast<int>(std::thread::hardware_concurrency()));
  if (!options.executor && !serial.empty()) {
    std::cerr << "note: one worker thread: controller '" << serial
              << "' has a Python law, whose calls take turns in a process (the GIL); "
                 "mpirun -n N or --shard I/N runs it on more cores (--threads N to choose)\n";
  }
  ProgressReporter reporter(study, style, options.stop_wait);
  options.observer = &reporter;
  try {
    StudyReport report = run_study(study, options);
    reporter.finish();
    return report;
  } catch (...) {
    reporter.finish();  // ends the bar's line before the error message
    throw;
  }
}

int finish_study(const StudyReport& report, const std::string& out_path) {
  // The file was closed by this process a moment ago: no need to verify it in a child process.
  print_results_summary(std::cout, out_path, read_results_summary(out_path, false),
                        STEWARTLAB_PAPER_TABLE);
  if (report.interrupted) {
    std::cerr << "stopped: " << report.trials_in_file << " of " << report.trials_total
              << " trials are in " << out_path << "; run again with --resume to add the rest\n";
    return 130;
  }
  std::cerr << "wrote " << out_path << " (" << report.trials_in_file << " trials, complete; "
            << report.trials_run << " run now)\n";
  return kExitOk;
}

}  // namespace stewartlab::cli
