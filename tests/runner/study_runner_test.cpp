// The study runner under stops, aborts and refused threads: a stop waits a bounded time for the
// running trials, an abort gives them up at once, and a thread the system refuses leaves the
// study to the threads that exist.
#include "stewartlab/runner/study_runner.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <system_error>
#include <thread>

#include "stewartlab/error.hpp"
#include "stewartlab/runner/thread_start.hpp"

namespace stewartlab {
namespace {

// A study whose every run takes far longer than the test: 1e4 s simulated, no signals kept.
LoadedStudy endless_study() {
  StudyOverrides o;
  o.trials = 8;
  o.timeseries = 0;
  o.duration = 1e4;
  return load_study(STEWARTLAB_SOURCE_DIR "/tests/data/short-study.toml", o);
}

std::string temp_results(const char* name) {
  return (std::filesystem::temp_directory_path() /
          (std::string("stewartlab-runner-") + name + "-" + std::to_string(getpid()) + ".h5"))
      .string();
}

TEST(StudyRunner, AStopWaitsForRunningTrialsAtMostStopWait) {
  const LoadedStudy study = endless_study();
  std::atomic<bool> stop{false};
  StudyOptions options;
  options.out = temp_results("stop");
  options.threads = 2;
  options.stop = &stop;
  options.stop_wait = 0.5;
  struct : StudyObserver {
    std::vector<std::int64_t> waited_for;
    void stopping(const std::vector<std::int64_t>& running) override { waited_for = running; }
  } observer;
  options.observer = &observer;
  std::vector<std::int64_t>& waited_for = observer.waited_for;
  std::chrono::steady_clock::time_point stopped;
  std::thread signal([&] {
    // The file appears once the study is prepared, as its workers start: a second later the
    // first trials run, however loaded the machine.
    while (!std::filesystem::exists(options.out)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    stopped = std::chrono::steady_clock::now();
    stop = true;
  });
  const StudyReport report = run_study(study, options);
  const auto ended = std::chrono::steady_clock::now();
  signal.join();
  const double after_stop = std::chrono::duration<double>(ended - stopped).count();
  std::filesystem::remove(options.out);
  EXPECT_TRUE(report.interrupted);
  EXPECT_EQ(report.trials_in_file, 0);  // the running trials were abandoned, not written
  EXPECT_EQ(report.trials_run, 0);
  ASSERT_FALSE(waited_for.empty());
  EXPECT_EQ(waited_for.front(), 0);
  // 0.5 s of waiting, and one control step per thread to give up.
  EXPECT_LT(after_stop, 10.0);
}

TEST(StudyRunner, AnAbortGivesUpRunningTrialsAtOnce) {
  const LoadedStudy study = endless_study();
  std::atomic<bool> stop{false}, abort{false};
  StudyOptions options;
  options.out = temp_results("abort");
  options.threads = 2;
  options.stop = &stop;
  options.abort = &abort;
  options.stop_wait = 1e6;
  std::chrono::steady_clock::time_point aborted;
  std::thread signal([&] {
    // As above: a second after the file appears, the first trials run.
    while (!std::filesystem::exists(options.out)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    stop = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    aborted = std::chrono::steady_clock::now();
    abort = true;
  });
  const StudyReport report = run_study(study, options);
  const auto ended = std::chrono::steady_clock::now();
  signal.join();
  std::filesystem::remove(options.out);
  EXPECT_TRUE(report.interrupted);
  EXPECT_EQ(report.trials_in_file, 0);
  // One control step per thread to give up (stop_wait would have waited 1e6 s).
  EXPECT_LT(std::chrono::duration<double>(ended - aborted).count(), 10.0);
}

TEST(StudyRunner, MoreRunsThanSixtyFourBitsCountAreRefusedNamingTrialsBeforeAnyFile) {
  StudyOverrides o;
  o.trials = std::int64_t{1} << 62;  // of two controllers: 2^63 runs
  o.timeseries = 0;
  const LoadedStudy study = load_study(STEWARTLAB_SOURCE_DIR "/tests/data/short-study.toml", o);
  StudyOptions options;
  options.out = temp_results("huge");
  try {
    run_study(study, options);
    FAIL() << "2^63 runs accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("key 'trials'"), std::string::npos) << err.what();
  }
  EXPECT_FALSE(std::filesystem::exists(options.out));
}

TEST(ThreadStart, ARefusedThreadLeavesTheOnesThatStarted) {
  std::atomic<int> ran{0};
  int created = 0;
  const ThreadCreator refuse_after_two = [&](const std::function<void()>& work) {
    if (created == 2)
      throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again));
    ++created;
    return std::thread(work);
  };
  StartedThreads pool = start_threads(
      5, [&] { ++ran; }, refuse_after_two);
  ASSERT_EQ(pool.threads.size(), 2u);
  EXPECT_FALSE(pool.refusal.empty());
  for (auto& t : pool.threads) t.join();
  EXPECT_EQ(ran, 2);
}

TEST(ThreadStart, AllThreadsStartWhenNoneIsRefused) {
  std::atomic<int> ran{0};
  StartedThreads pool = start_threads(3, [&] { ++ran; });
  for (auto& t : pool.threads) t.join();
  EXPECT_EQ(ran, 3);
  EXPECT_TRUE(pool.refusal.empty());
}

}  // namespace
}  // namespace stewartlab
