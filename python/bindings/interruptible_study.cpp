#include "interruptible_study.hpp"

#include <pybind11/pybind11.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

namespace py = pybind11;

namespace stewartlab::python {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPollPeriod = std::chrono::milliseconds(100);
// After the wait (stop_wait, or at once on a second signal): the runner's writer notices within
// its poll period, then ends its abandoned runs at their next control step and closes the file.
constexpr auto kCloseGrace = std::chrono::seconds(1);

// What the study's thread uses, shared with the caller's: a thread left behind keeps it alive.
// It observes its study to know the trials in the file, in case the study's thread is left behind.
struct StudyRun : StudyObserver {
  explicit StudyRun(const LoadedStudy& s) : study(s) {}
  void trial_written(const TrialOutcome&, std::int64_t done, std::int64_t total) override {
    trials_planned = total;
    trials_in_file = done;
  }
  const LoadedStudy study;  // a copy: the caller's Study may be gone before a stuck thread
  StudyOptions options;
  std::atomic<bool> stop{false}, abort{false}, done{false};
  std::atomic<std::int64_t> trials_in_file{-1};  // -1: none written by this call yet
  std::atomic<std::int64_t> trials_planned{0};   // set before trials_in_file
  StudyReport report;
  std::exception_ptr failure;
};

// What the KeyboardInterrupt says: whether trials were left running, what the file holds.
std::string stop_message(const StudyOptions& options, std::int64_t trials, bool left_behind) {
  std::ostringstream msg;
  msg << "run_study stopped by a signal: ";
  if (left_behind) {
    msg << "its running trials did not end within stop_wait (" << options.stop_wait
        << " s; after a second signal, 1 s) and are left running on their thread; ";
  }
  if (trials < 0) {
    msg << "no trial was finished by this call";
  } else {
    msg << trials << " finished trials are in " << options.out;
  }
  msg << (left_behind ? "; resume=True in a new process completes the file"
                      : "; resume=True completes the file");
  return msg.str();
}

}  // namespace

StudyReport run_study_until_interrupted(const LoadedStudy& study, StudyOptions options,
                                        const py::object& progress) {
  auto run = std::make_shared<StudyRun>(study);
  options.stop = &run->stop;
  options.abort = &run->abort;
  options.observer = run.get();
  run->options = std::move(options);
  std::optional<py::error_already_set> interruption;  // the first signal's exception
  bool left_behind = false;
  std::int64_t told = -1;  // the trials in the file progress was last told of
  {
    py::gil_scoped_release release;
    std::thread runner([run] {
      try {
        run->report = run_study(run->study, run->options);
      } catch (...) {
        run->failure = std::current_exception();
      }
      run->done = true;
    });
    Clock::time_point deadline;
    while (!run->done) {
      std::this_thread::sleep_for(kPollPeriod);
      if (interruption && Clock::now() >= deadline) {
        left_behind = !run->done;
        break;
      }
      py::gil_scoped_acquire acquire;
      bool raised = PyErr_CheckSignals() != 0;
      const std::int64_t in_file = run->trials_in_file;
      if (!raised && !interruption && !progress.is_none() && in_file > told) {
        told = in_file;
        try {
          progress(in_file, run->trials_planned.load());
        } catch (py::error_already_set& err) {
          err.restore();  // fetched below as a signal's exception is
          raised = true;
        }
      }
      if (!raised) continue;
      if (!interruption) {
        interruption.emplace();  // fetches the exception, to be raised once the study has ended
        run->stop = true;
        deadline = Clock::now() + kCloseGrace +
                   std::chrono::duration_cast<Clock::duration>(
                       std::chrono::duration<double>(run->options.stop_wait));
      } else {
        PyErr_Clear();  // a second signal: the first one's exception is raised
        run->abort = true;
        deadline = std::min(deadline, Clock::now() + kCloseGrace);
      }
    }
    if (left_behind) {
      runner.detach();
    } else {
      runner.join();
    }
  }
  if (interruption) {
    if (!left_behind && run->failure) std::rethrow_exception(run->failure);
    if (!interruption->matches(PyExc_KeyboardInterrupt)) throw std::move(*interruption);
    const std::int64_t trials = left_behind ? run->trials_in_file.load()
                                            : run->report.trials_in_file;
    PyErr_SetString(PyExc_KeyboardInterrupt,
                    stop_message(run->options, trials, left_behind).c_str());
    throw py::error_already_set();
  }
  if (run->failure) std::rethrow_exception(run->failure);
  // The last trials are written after the last poll (or none, resuming a complete file).
  if (!progress.is_none() && run->report.trials_in_file != told) {
    progress(run->report.trials_in_file, run->report.trials_total);
  }
  return std::move(run->report);
}

}  // namespace stewartlab::python
