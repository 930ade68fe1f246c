#include "interruptible_study.hpp"

#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <sstream>

#include "interruptible_job.hpp"

namespace py = pybind11;

namespace stewartlab::python {

namespace {

// What the study's thread uses, shared with the caller's: a thread left behind keeps it alive.
// It observes its study to know the trials in the file, in case the study's thread is left behind.
struct StudyRun : InterruptibleJob, StudyObserver {
  explicit StudyRun(const LoadedStudy& s) : study(s) {}
  void run() override { report = run_study(study, options); }
  void trial_written(const TrialOutcome&, std::int64_t done, std::int64_t total) override {
    trials_planned = total;
    trials_in_file = done;
  }
  const LoadedStudy study;  // a copy: the caller's Study may be gone before a stuck thread
  StudyOptions options;
  std::atomic<std::int64_t> trials_in_file{-1};  // -1: none written by this call yet
  std::atomic<std::int64_t> trials_planned{0};   // set before trials_in_file
  StudyReport report;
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
  std::int64_t told = -1;  // the trials in the file progress was last told of
  std::function<void()> poll;
  if (!progress.is_none()) {
    poll = [&] {
      const std::int64_t in_file = run->trials_in_file;
      if (in_file > told) {
        told = in_file;
        progress(in_file, run->trials_planned.load());
      }
    };
  }
  JobEnd end = run_interruptible(run, run->options.stop_wait, poll);
  raise_job_end(end, *run, [&] {
    const std::int64_t trials =
        end.left_behind ? run->trials_in_file.load() : run->report.trials_in_file;
    return stop_message(run->options, trials, end.left_behind);
  });
  // The last trials are written after the last poll (or none, resuming a complete file).
  if (!progress.is_none() && run->report.trials_in_file != told) {
    progress(run->report.trials_in_file, run->report.trials_total);
  }
  return std::move(run->report);
}

}  // namespace stewartlab::python
