// `stewartlab study` and `simulate` end to end: trial counts past 2^31, an existing output
// file, and signals: the first stops within --stop-wait, the second abandons at once.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_cli.hpp"

namespace stewartlab {
namespace {

using testing::Result;
using testing::run_cli;
using testing::run_shell;

const std::string kShort = STEWARTLAB_SOURCE_DIR "/tests/data/short-study.toml";

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "stewartlab-study-cli-" + std::to_string(getpid()) + "-" + name;
}

TEST(StudyCommand, RunsPast64BitsAreRefusedBeforeAnyFileIsWritten) {
  const std::string out = temp_path("huge.h5");
  // Of the short study's two controllers: 2^63 and 2^64 runs.
  for (const char* trials : {"4611686018427387904", "9223372036854775807"}) {
    const Result r = run_cli("study " + kShort + " --out " + out + " --trials " + trials);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("key 'trials'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(trials), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(SimulateCommand, AnExistingFileIsRefusedWithoutSuggestingResume) {
  const std::string out = temp_path("exists.h5");
  std::ofstream(out) << "x";
  const Result r =
      run_cli("simulate --controller tsmc_prototype --study " + kShort + " --out " + out);
  std::filesystem::remove(out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("--resume"), std::string::npos) << r.err;
}

// short-study.toml's crosscheck_every (50) would check trial 0: one run on the fast plant would
// cost a Simbody run besides. simulate checks only when asked, and only the fast plant.
TEST(SimulateCommand, TheTaskSpacePlantIsCrossCheckedOnlyWhenAsked) {
  const std::string out = temp_path("simulate-check.h5");
  const std::string run = "simulate --controller tsmc_prototype --study " + kShort +
                          " --duration 0.05 --overwrite --out " + out;
  const Result unchecked = run_cli(run + " --plant task_space");
  ASSERT_EQ(unchecked.exit_code, 0) << unchecked.err;
  EXPECT_EQ(unchecked.out.find("cross-check"), std::string::npos) << unchecked.out;
  const Result checked = run_cli(run + " --plant task_space --crosscheck");
  ASSERT_EQ(checked.exit_code, 0) << checked.err;
  EXPECT_NE(checked.out.find("cross-check against Simbody: 1 run(s) checked"), std::string::npos)
      << checked.out;
  EXPECT_NE(checked.out.find("0 above the tolerance"), std::string::npos) << checked.out;
  const Result on_simbody = run_cli(run + " --plant simbody --crosscheck");
  std::filesystem::remove(out);
  EXPECT_EQ(on_simbody.exit_code, 2) << on_simbody.err;
  EXPECT_NE(on_simbody.err.find("--crosscheck checks the task-space plant"), std::string::npos)
      << on_simbody.err;
}

TEST(StudyCommand, ACrosscheckAboveItsToleranceIsReportedOnStderrInTheSummaryAndByInfo) {
  const std::string study = temp_path("crosscheck.toml"), out = temp_path("crosscheck.h5");
  // No two plants agree to 1e-300 m: every checked run (one per trial, the laws in turn) is
  // above it.
  std::ofstream(study) << "extends = \"" << kShort << "\"\nname = \"crosscheck\"\ntrials = 2\n"
                       << "[run]\nduration = 0.2\n[plant]\ntype = \"task_space\"\n"
                       << "crosscheck_every = 1\ncrosscheck_tolerance = 1e-300\n";
  const Result r = run_cli("study " + study + " --out " + out);
  const Result info = run_cli("info " + out);
  std::filesystem::remove(out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* trial :
       {"warning: trial 0, tsmc_prototype", "warning: trial 1, computed_torque"}) {
    EXPECT_NE(r.err.find(trial), std::string::npos) << r.err;
  }
  EXPECT_NE(r.err.find("plant.crosscheck_tolerance (1e-300 m, rad)"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("cross-check against Simbody: 2 run(s) checked"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("2 above the tolerance 1e-300"), std::string::npos) << r.out;
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("cross-check against Simbody: 2 run(s) checked"), std::string::npos)
      << info.out;
  EXPECT_NE(info.out.find("2 above the tolerance 1e-300"), std::string::npos) << info.out;
}

TEST(StudyCommand, AFailedRunIsCountedNotShownAsNumbers) {
  const std::string study = temp_path("diverging.toml"), out = temp_path("diverging.h5");
  std::ofstream(study) << "extends = \"" << kShort << "\"\nname = \"diverging\"\ntrials = 1\n"
                       << "[controllers.wild]\nlaw = \"tsmc_prototype\"\nk1 = 1e12\n";
  const Result r = run_cli("study " + study + " --out " + out);
  std::filesystem::remove(out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line, row;
  while (std::getline(lines, line)) {
    if (line.rfind("wild ", 0) == 0) row = line;
  }
  ASSERT_FALSE(row.empty()) << r.out;
  // No ok run: every median of the ok runs is '-', and the failure is a count.
  std::istringstream fields(row);
  std::string name, law, runs, rate, interval, cell;
  fields >> name >> law >> runs >> rate >> interval;
  EXPECT_EQ(law, "tsmc_prototype") << row;
  EXPECT_EQ(runs, "0/1") << row;
  // 1 of 1 failed: 100 %, and the exact (Clopper-Pearson) 95 % interval's lower end is the p
  // with p^1 = 0.025.
  EXPECT_EQ(rate + " " + interval, "100 (2.5-100.0)") << row;
  for (int k = 0; k < 8; ++k) {
    fields >> cell;
    EXPECT_EQ(cell, "-") << row;
  }
  fields >> cell;  // the wall time, of every run
  EXPECT_NE(cell, "-") << row;
  // k1 = 1e12 throws a leg out of its stroke within the first control period (the task-space
  // plant and a tight Simbody run agree).
  EXPECT_NE(row.find("1 stroke_limit"), std::string::npos) << row;
  // And why, below the table.
  EXPECT_NE(r.out.find("trial 0, wild: stroke_limit: "), std::string::npos) << r.out;
}

// A study whose runs take far longer than the test (1e4 s simulated each).
std::string endless_study() {
  const std::string path = temp_path("endless.toml");
  std::ofstream(path) << "extends = \"" << kShort << "\"\nname = \"endless\"\ntimeseries = 0\n"
                      << "[run]\nduration = 1e4\n";
  return path;
}

struct Stopped {
  Result result;
  double seconds;
};

// Far below the runs' 1e4 s that a study which did not stop would take; above the 10 to 12 s the
// stop takes in CI under the sanitizers (start-up, 2 s, the wait), which a loaded machine triples.
constexpr double kStoppedWithin = 60.0;  // s

// Starts the endless study and sends SIGTERM 2 s after its file appears, when its first trials
// run (and again `second_after` s later, if >= 0).
Stopped stop_study(const std::string& out, double stop_wait, double second_after) {
  std::string script = std::string(STEWARTLAB_CLI) + " study " + endless_study() + " --out " + out +
                       " --threads 2 --stop-wait " + std::to_string(stop_wait) +
                       " & pid=$!; while [ ! -f " + out +
                       " ]; do sleep 0.1; done; sleep 2; kill -TERM $pid;";
  if (second_after >= 0) script += " sleep " + std::to_string(second_after) + "; kill -TERM $pid;";
  script += " wait $pid";
  const auto start = std::chrono::steady_clock::now();
  Result r = run_shell(script);
  return {r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

TEST(StudyCommand, ASignalWaitsAtMostStopWaitThenAbandonsTheRunningTrials) {
  const std::string out = temp_path("stopped.h5");
  const Stopped s = stop_study(out, 1.0, -1);
  EXPECT_EQ(s.result.exit_code, 130) << s.result.err;
  EXPECT_NE(s.result.err.find("waiting at most 1 s for 1 running trial(s) (0)"), std::string::npos)
      << s.result.err;
  EXPECT_LT(s.seconds, kStoppedWithin);
  const Result info = run_cli("info " + out);
  std::filesystem::remove(out);
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("trials: 0 of 4"), std::string::npos) << info.out;
}

TEST(StudyCommand, ASecondSignalAbandonsTheRunningTrialsAtOnce) {
  const std::string out = temp_path("aborted.h5");
  const Stopped s = stop_study(out, 1e5, 0.5);
  EXPECT_EQ(s.result.exit_code, 130) << s.result.err;
  EXPECT_LT(s.seconds, kStoppedWithin);
  const Result info = run_cli("info " + out);
  std::filesystem::remove(out);
  EXPECT_EQ(info.exit_code, 0) << info.err;
}

}  // namespace
}  // namespace stewartlab
