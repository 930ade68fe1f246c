#include "stewartlab/runner/run_scheduler.hpp"

#include <stdexcept>
#include <utility>

#include "stewartlab/runner/freed_memory_reuse.hpp"
#include "stewartlab/runner/thread_start.hpp"

namespace stewartlab {

namespace {

// Prepared trials ahead of the writer, per worker thread: enough to keep every thread busy while
// the writer waits for a slow trial, few enough that memory does not grow with planned trials.
// The slowest are a task-space study's checked trials, whose run repeated on Simbody costs about
// twenty other runs: with fewer trials ahead, the other threads (or MPI ranks) stall behind it.
// A trial that keeps its signals holds megabytes where another holds kilobytes, so it counts as
// eight.
constexpr std::size_t kTrialsAheadPerThread = 32;
constexpr std::size_t kWeightOfKeptSignals = 8;

std::size_t window_weight(const TrialOutcome& trial) {
  return trial.keep_timeseries ? kWeightOfKeptSignals : 1;
}

constexpr auto kPollPeriod = std::chrono::milliseconds(100);  // for stop and abort flags

}  // namespace

RunScheduler::RunScheduler(const StudySpec& spec, std::function<bool(std::int64_t)> to_run,
                           RunExecutor executor, StopFlags flags, StudyObserver& observer,
                           std::int64_t runs_done, std::int64_t runs_total)
    : spec_(spec),
      to_run_(std::move(to_run)),
      executor_(std::move(executor)),
      flags_(flags),
      observer_(observer),
      controllers_(spec.controllers.size()),
      window_limit_(kTrialsAheadPerThread * static_cast<std::size_t>(executor_.slots)),
      runs_total_(runs_total),
      runs_done_(runs_done) {
  skip_done();
}

RunScheduler::~RunScheduler() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    abandon_ = true;
  }
  space_.notify_all();
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void RunScheduler::skip_done() {
  while (next_id_ < spec_.trials && !to_run_(next_id_)) ++next_id_;
}

void RunScheduler::start() {
  keep_freed_memory_for_reuse();  // a kept trial's megabytes, for the next trial
  StartedThreads pool = start_threads(executor_.slots, [this] { work(); });
  threads_ = std::move(pool.threads);
  if (threads_.empty()) {
    throw std::runtime_error("no worker thread could be started: " + pool.refusal);
  }
  if (!pool.refusal.empty()) {
    observer_.thread_shortage(static_cast<int>(threads_.size()), executor_.slots, pool.refusal);
  }
}

void RunScheduler::work() {
  const int executor_slot = next_slot_++;  // the executor slot this thread drives
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    if (quit_ || !failure_.empty() || abandon_) return;
    Slot* slot = nullptr;
    if (!window_.empty() && window_.back().started < controllers_) {
      slot = &window_.back();  // a stop lets the started trials finish, so that none is lost
    } else if (stopping() || next_id_ >= spec_.trials) {
      return;
    } else if (window_weight_ >= window_limit_) {
      space_.wait_for(lock, kPollPeriod);
      continue;
    } else {
      slot = &window_.emplace_back(Slot{prepare_trial(spec_, next_id_)});
      window_weight_ += window_weight(slot->outcome);
      ++next_id_;
      skip_done();
    }
    const std::size_t c = slot->started++;
    TrialOutcome& trial = slot->outcome;
    lock.unlock();
    try {
      ControllerRun run = executor_.run(executor_slot, trial, c, &abandon_);
      lock.lock();
      trial.runs[c] = std::move(run);
      ++slot->done;
      ++runs_done_;
      if (!abandon_) observer_.run_done(trial.runs[c].result, runs_done_, runs_total_);
    } catch (const std::exception& err) {
      lock.lock();
      failure_ = "trial " + std::to_string(trial.id) + ", controller " +
                 spec_.controllers[c].name + ": " + err.what();
    }
    finished_.notify_all();
  }
}

bool RunScheduler::writer_may_go() {
  if (!failure_.empty()) return true;
  if (flags_.abort && flags_.abort->load()) {
    abandon_ = true;
    return true;
  }
  if (!window_.empty() && window_.front().done == controllers_) return true;
  if (window_.empty() && (stopping() || next_id_ >= spec_.trials)) return true;
  if (stopping() && !stop_seen_) {
    stop_seen_ = true;
    stop_deadline_ = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(flags_.stop_wait));
    std::vector<std::int64_t> running;
    for (const Slot& s : window_) running.push_back(s.outcome.id);
    observer_.stopping(running);
  }
  if (stop_seen_ && std::chrono::steady_clock::now() >= stop_deadline_) {
    abandon_ = true;
    return true;
  }
  return false;
}

std::optional<TrialOutcome> RunScheduler::next_trial() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!writer_may_go()) finished_.wait_for(lock, kPollPeriod);
  if (abandon_ || !failure_.empty() || window_.empty() || window_.front().done != controllers_) {
    return std::nullopt;
  }
  TrialOutcome outcome = std::move(window_.front().outcome);
  window_weight_ -= window_weight(outcome);
  window_.pop_front();
  space_.notify_all();
  return outcome;
}

void RunScheduler::fail(const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  failure_ = why;
  abandon_ = true;  // the file cannot take more: the running trials are lost anyway
}

void RunScheduler::finish() {
  {
    // Workers start nothing once the writer has finished, and give up what they run (nothing,
    // unless the writer gave up: an abort, a stop that waited long enough, a failure).
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    abandon_ = true;
  }
  space_.notify_all();
  for (auto& t : threads_) t.join();
  threads_.clear();
  if (!failure_.empty()) throw std::runtime_error(failure_);
}

}  // namespace stewartlab
