// The scheduler's window of trials ahead of the writer: a slow trial at its front (a task-space
// study's checked trial) does not stall the other threads for long, and trials that keep their
// signals (megabytes each) are held fewer at a time.
#include "stewartlab/runner/run_scheduler.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace stewartlab {
namespace {

// Counts the runs done.
struct RunCounter : StudyObserver {
  std::atomic<std::int64_t> runs{0};
  void run_done(const RunResult&, std::int64_t done, std::int64_t) override { runs = done; }
};

// With trial 0's first run held until released and every other run instant on two threads: how many
// runs the free thread does before the window stops it.
std::int64_t runs_done_behind_a_held_trial(std::int64_t timeseries) {
  StudyOverrides o;
  o.trials = 1000;
  o.timeseries = timeseries;
  const LoadedStudy study = load_study(STEWARTLAB_SOURCE_DIR "/tests/data/short-study.toml", o);
  std::atomic<bool> release{false};
  RunExecutor executor{2, [&](int, const TrialOutcome& trial, std::size_t c,
                              const std::atomic<bool>* abandon) {
                         while (trial.id == 0 && c == 0 && !release && !(abandon && *abandon)) {
                           std::this_thread::sleep_for(std::chrono::milliseconds(1));
                         }
                         return ControllerRun{};
                       }};
  RunCounter counter;
  const std::int64_t runs_total =
      study.spec.trials * static_cast<std::int64_t>(study.spec.controllers.size());
  RunScheduler scheduler(study.spec, [](std::int64_t) { return true; }, executor, StopFlags{},
                         counter, 0, runs_total);
  scheduler.start();
  // Until the count settles: the free thread waits for room in the window.
  std::int64_t seen = -1;
  for (int k = 0; k < 100 && counter.runs != seen; ++k) {
    seen = counter.runs;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const std::int64_t behind = counter.runs;
  release = true;
  std::int64_t written = 0;
  while (scheduler.next_trial()) ++written;
  scheduler.finish();
  EXPECT_EQ(written, study.spec.trials);  // the window lets every trial through in the end
  return behind;
}

TEST(RunScheduler, OtherThreadsRunManyTrialsAheadOfASlowOne) {
  // Two controllers per trial; the held trial's second run is among them.
  const std::int64_t runs = runs_done_behind_a_held_trial(0);
  EXPECT_GE(runs, 2 * 40);  // 32 trials per thread, the held one among them
  EXPECT_LT(runs, 2 * 1000);
}

TEST(RunScheduler, TrialsKeepingSignalsAreHeldFewerAtATime) {
  const std::int64_t runs = runs_done_behind_a_held_trial(-1);
  EXPECT_GE(runs, 2 * 4);
  EXPECT_LE(runs, 2 * 8);  // 4 per thread: each counts as 8 of the thread's 32
}

}  // namespace
}  // namespace stewartlab
