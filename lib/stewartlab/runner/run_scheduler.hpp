#pragma once
// The scheduler of a study's runs: the (trial, controller) runs of the trials to do, spread over
// worker threads, with the complete trials handed out in id order for writing. Trials are
// prepared as the workers reach them, a bounded window ahead of the writer, so that memory does
// not grow with the trials planned.
//
// Stopping: once `stop` is set no new trial starts; the started ones finish, for at most
// `stop_wait` seconds, after which they are abandoned (never handed out). `abort` abandons them
// at once; so does a run's failure, which finish() then throws.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "stewartlab/runner/study_observer.hpp"
#include "stewartlab/runner/trial_runs.hpp"

namespace stewartlab {

struct StopFlags {
  const std::atomic<bool>* stop = nullptr;   // start no new trial
  double stop_wait = 30.0;                   // s the started ones get after a stop
  const std::atomic<bool>* abort = nullptr;  // abandon the running trials at once
};

class RunScheduler {
 public:
  // `to_run(id)`: whether trial id (0 .. spec.trials - 1) is one to run; `runs_done`: the runs
  // already in the file, counted in the observer's progress with `runs_total`.
  RunScheduler(const StudySpec& spec, std::function<bool(std::int64_t)> to_run,
               RunExecutor executor, StopFlags flags, StudyObserver& observer,
               std::int64_t runs_done, std::int64_t runs_total);
  ~RunScheduler();  // gives up what still runs and joins the threads
  RunScheduler(const RunScheduler&) = delete;
  RunScheduler& operator=(const RunScheduler&) = delete;

  // Starts executor.slots worker threads (fewer if the system refuses some: the observer hears
  // of it); throws when none could be started.
  void start();
  // The oldest trial once all its runs are done; none when there is no more to hand out: all
  // done, a stop with no trial left running, or a reason to give up (abort, a stop that waited
  // long enough, a failure).
  std::optional<TrialOutcome> next_trial();
  // Gives up the running trials: the writer cannot take more (`why` is thrown by finish()).
  void fail(const std::string& why);
  // Gives up what still runs, joins the threads, and throws a run's failure (or fail()'s).
  void finish();

 private:
  // A trial between its preparation and its writing: how many of its runs were started and done.
  struct Slot {
    TrialOutcome outcome;
    std::size_t started = 0;
    std::size_t done = 0;
  };

  void work();
  void skip_done();  // under the lock: next_id_ to the next trial to run
  bool stopping() const { return flags_.stop && flags_.stop->load(); }
  // Under the lock: whether the writer stops waiting (the oldest trial complete, the end of the
  // work, or a reason to give up); says a stop once to the observer.
  bool writer_may_go();

  const StudySpec& spec_;
  const std::function<bool(std::int64_t)> to_run_;
  const RunExecutor executor_;
  const StopFlags flags_;
  StudyObserver& observer_;
  const std::size_t controllers_;
  const std::size_t window_limit_;
  const std::int64_t runs_total_;

  std::mutex mutex_;
  std::condition_variable finished_, space_;
  std::deque<Slot> window_;  // in id order; deque keeps references to elements valid
  std::size_t window_weight_ = 0;  // its trials, those keeping signals weighing more
  std::int64_t next_id_ = 0;
  std::int64_t runs_done_;
  std::string failure_;
  std::atomic<bool> abandon_{false};  // running trials are given up
  bool quit_ = false;                 // the writer has finished: workers start nothing more
  std::atomic<int> next_slot_{0};
  bool stop_seen_ = false;
  std::chrono::steady_clock::time_point stop_deadline_;
  std::vector<std::thread> threads_;
};

}  // namespace stewartlab
