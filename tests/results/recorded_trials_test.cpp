// ResultsFile::recorded_trials: a trial appended to a results file reads back as the record it
// was written from (draws, seed, and per controller the status, message, every metric, the
// theory bounds, the cross-check and the requirement margins), from the writer that wrote it and
// from a resume of its file; a resume dropped before a trial of its own (a search's refusal of
// the draws it read back) leaves the file and its journal as they were.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "stewartlab/results/results_file.hpp"

namespace stewartlab {
namespace {

// Every field a distinct number: a value read into the wrong field shows.
RunResult run_result(double base, RunStatus status) {
  RunResult r;
  r.status = status;
  r.message = status == RunStatus::ok ? "" : "cut short at " + std::to_string(base);
  Metrics& m = r.metrics;
  Vec6* sixes[] = {&m.itse,
                   &m.iae,
                   &m.rms_error,
                   &m.max_abs_error_final,
                   &m.settling_time,
                   &m.recovery_time,
                   &m.rms_force,
                   &m.peak_force,
                   &m.chattering,
                   &m.saturation_time,
                   &m.peak_demanded_force,
                   &m.e_bound_final,
                   &m.e_dot_bound_final};
  double v = base;
  for (Vec6* six : sixes) {
    for (int i = 0; i < 6; ++i) (*six)[i] = v += 1.0;
  }
  m.s_initial = v += 1.0;
  m.s_bound_final = v += 1.0;
  m.duration = v += 1.0;
  r.wall_time = v += 1.0;
  r.requirement_margins = {-(v += 1.0), v += 1.0};
  return r;
}

class RecordedTrialsTest : public ::testing::Test {
 protected:
  std::string path = (std::filesystem::temp_directory_path() /
                      ("stewartlab-recorded-test-" + std::to_string(::getpid()) + ".h5"))
                         .string();
  ResultsHeader header;
  std::vector<RunResult> results;  // per trial and controller: trial * 2 + c
  TheoryBounds bounds;
  CrosscheckError crosscheck;

  void SetUp() override {
    header.study = "s";
    header.config = "[study]\nname = 's'\n";
    header.trials = 2;
    header.controllers = {"a", "b"};
    header.params = {{"payload_mass", "kg", "the payload", "uniform"},
                     {"friction_coeff", "N s/m", "friction", "uniform"}};
    header.requirements = {{"r1", "m"}, {"r2", "N"}};
    for (int k = 0; k < 6; ++k) {
      results.push_back(run_result(100.0 * k, k == 3 ? RunStatus::diverged : RunStatus::ok));
    }
    bounds.delta = 0.5;
    bounds.e_bound << 1, 2, 3, 4, 5, 6;
    bounds.e_dot_bound = 0.25;
    bounds.t1 = 0.125;
    crosscheck.pose << 7, 8, 9, 10, 11, 12;
    crosscheck.force << 13, 14, 15, 16, 17, 18;
  }
  void TearDown() override {
    for (const char* beside : {"", ".journal", ".tmp", ".journal.tmp"}) {
      std::filesystem::remove(path + beside);
    }
  }

  TrialRecord record(std::int64_t id) const {
    TrialRecord t;
    t.id = id;
    t.seed = 1000 + static_cast<std::uint64_t>(id);
    t.params.recorded = {10.0 + static_cast<double>(id), 900.0 - static_cast<double>(id)};
    for (std::size_t c = 0; c < 2; ++c) {
      t.runs.push_back({&results[static_cast<std::size_t>(id) * 2 + c], bounds, crosscheck});
    }
    return t;
  }

  void expect_recorded(const std::vector<RecordedTrial>& trials) const {
    ASSERT_EQ(trials.size(), 2u);
    for (std::int64_t id = 0; id < 2; ++id) {
      const RecordedTrial& t = trials[static_cast<std::size_t>(id)];
      const TrialRecord written = record(id);
      EXPECT_EQ(t.id, id);
      EXPECT_EQ(t.seed, written.seed);
      EXPECT_EQ(t.params, written.params.recorded);
      ASSERT_EQ(t.runs.size(), 2u);
      for (std::size_t c = 0; c < 2; ++c) {
        const RunResult& want = *written.runs[c].result;
        const RunResult& got = t.runs[c].result;
        EXPECT_EQ(got.status, want.status);
        EXPECT_EQ(got.message, want.message);
        EXPECT_EQ(got.metrics.itse, want.metrics.itse);
        EXPECT_EQ(got.metrics.iae, want.metrics.iae);
        EXPECT_EQ(got.metrics.rms_error, want.metrics.rms_error);
        EXPECT_EQ(got.metrics.max_abs_error_final, want.metrics.max_abs_error_final);
        EXPECT_EQ(got.metrics.settling_time, want.metrics.settling_time);
        EXPECT_EQ(got.metrics.recovery_time, want.metrics.recovery_time);
        EXPECT_EQ(got.metrics.rms_force, want.metrics.rms_force);
        EXPECT_EQ(got.metrics.peak_force, want.metrics.peak_force);
        EXPECT_EQ(got.metrics.chattering, want.metrics.chattering);
        EXPECT_EQ(got.metrics.saturation_time, want.metrics.saturation_time);
        EXPECT_EQ(got.metrics.peak_demanded_force, want.metrics.peak_demanded_force);
        EXPECT_EQ(got.metrics.e_bound_final, want.metrics.e_bound_final);
        EXPECT_EQ(got.metrics.e_dot_bound_final, want.metrics.e_dot_bound_final);
        EXPECT_EQ(got.metrics.s_initial, want.metrics.s_initial);
        EXPECT_EQ(got.metrics.s_bound_final, want.metrics.s_bound_final);
        EXPECT_EQ(got.metrics.duration, want.metrics.duration);
        EXPECT_EQ(got.wall_time, want.wall_time);
        EXPECT_EQ(got.requirement_margins, want.requirement_margins);
        EXPECT_EQ(t.runs[c].bounds.delta, bounds.delta);
        EXPECT_EQ(t.runs[c].bounds.e_bound, bounds.e_bound);
        EXPECT_EQ(t.runs[c].bounds.e_dot_bound, bounds.e_dot_bound);
        EXPECT_EQ(t.runs[c].bounds.t1, bounds.t1);
        EXPECT_EQ(t.runs[c].crosscheck.pose, crosscheck.pose);
        EXPECT_EQ(t.runs[c].crosscheck.force, crosscheck.force);
      }
    }
  }
};

TEST_F(RecordedTrialsTest, ReadsBackWhatWasAppendedAndWhatAResumeKept) {
  {
    ResultsFile file = ResultsFile::create(path, header, false, OptionSpelling::command_line);
    EXPECT_TRUE(file.recorded_trials().empty());
    file.append(record(0));
    file.append(record(1));
    expect_recorded(file.recorded_trials());
    file.close();
  }
  ResultsFile resumed = ResultsFile::resume(path, header, OptionSpelling::command_line);
  expect_recorded(resumed.recorded_trials());
  resumed.close();
}

std::string contents(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The file's inode: a file put on the path by a rename is another one.
ino_t inode(const std::string& file) {
  struct stat s {};
  return ::stat(file.c_str(), &s) == 0 ? s.st_ino : 0;
}

TEST_F(RecordedTrialsTest, AResumeDroppedBeforeATrialOfItsOwnLeavesTheFileAsItWas) {
  header.trials = 3;  // incomplete with two: the journal stays beside the file
  {
    ResultsFile file = ResultsFile::create(path, header, false, OptionSpelling::command_line);
    file.append(record(0));
    file.append(record(1));
    file.close();
  }
  const std::string file_bytes = contents(path), journal_bytes = contents(path + ".journal");
  const ino_t written = inode(path);
  ASSERT_FALSE(journal_bytes.empty());
  {
    ResultsFile resumed = ResultsFile::resume(path, header, OptionSpelling::command_line);
    expect_recorded(resumed.recorded_trials());
  }  // dropped, as a refusal's exception drops it
  EXPECT_EQ(inode(path), written);
  EXPECT_TRUE(contents(path) == file_bytes);
  EXPECT_TRUE(contents(path + ".journal") == journal_bytes);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_FALSE(std::filesystem::exists(path + ".journal.tmp"));
  const ino_t kept = inode(path);
  {
    // Closed, it is the file's continuation: on the path, though no trial came.
    ResultsFile resumed = ResultsFile::resume(path, header, OptionSpelling::command_line);
    resumed.close();
  }
  EXPECT_NE(inode(path), kept);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  {
    ResultsFile resumed = ResultsFile::resume(path, header, OptionSpelling::command_line);
    resumed.append(record(2));
    resumed.close();
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".journal"));  // complete: no journal
  ResultsFile complete = ResultsFile::resume(path, header, OptionSpelling::command_line);
  EXPECT_EQ(complete.trial_ids(), (std::vector<std::int64_t>{0, 1, 2}));
  complete.close();
}

}  // namespace
}  // namespace stewartlab
