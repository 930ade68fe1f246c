#pragma once
// A long job of the library (a study, a search) run from Python: on a thread of its own while
// the caller's thread, without the GIL but for a moment every 100 ms, asks Python whether a
// signal came (PyErr_CheckSignals runs the handlers, hence KeyboardInterrupt). The command
// line's rules: the first signal stops (the job starts nothing new; what runs gets at most
// stop_wait seconds), a second one abandons it at once.
//
// Running work that never reaches its next control step (a Python law that sleeps or spins, a
// plant that never reaches the control instant) cannot be abandoned: once the wait is over the
// exception is raised all the same and the job's thread is left behind, owning what it uses
// (the job is shared with it), with its file as a killed command leaves it.
#include <pybind11/pybind11.h>

#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace stewartlab::python {

// What the job's thread and the caller's share. run() reads stop and abort (given to the
// library's options as pointers) and must not touch Python unless it takes the GIL.
struct InterruptibleJob {
  virtual ~InterruptibleJob() = default;
  virtual void run() = 0;
  std::atomic<bool> stop{false}, abort{false}, done{false};
  std::exception_ptr failure;  // what run() threw
};

struct JobEnd {
  std::optional<pybind11::error_already_set> interruption;  // the first signal's, or poll's
  bool left_behind = false;                                 // the job's thread still runs, detached
};

// Throws InputError naming `function` (run_study, run_search) unless stop_wait is a number of
// seconds from 0 to 1e6.
void check_stop_wait(const std::string& function, double stop_wait);

// Runs `job` to its end, or to a signal and the wait that follows it. Call with the GIL held.
// `poll` (empty: none), called with the GIL at each poll until a signal comes, may raise
// (error_already_set): that stops the job as a signal does, and is raised in the end.
JobEnd run_interruptible(const std::shared_ptr<InterruptibleJob>& job, double stop_wait,
                         const std::function<void()>& poll);

// After run_interruptible: raises the job's error, or after a signal a KeyboardInterrupt saying
// `message()` (what the job's file holds), or poll's own exception; returns when none happened.
void raise_job_end(JobEnd& end, const InterruptibleJob& job,
                   const std::function<std::string()>& message);

}  // namespace stewartlab::python
