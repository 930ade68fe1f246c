// The journal of finished trials: what is appended reads back byte for byte; a torn or damaged
// last record is ignored (the trials before it stay); a file that is not a journal is an input
// error.
#include "stewartlab/results/trial_journal.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "stewartlab/error.hpp"

namespace stewartlab {
namespace {

JournalTrial trial(std::int64_t id) {
  JournalTrial t;
  t.id = id;
  t.keep_timeseries = id == 0;
  const double values[3] = {1.5 * id, -2.0, 1e-300};
  const auto* bytes = reinterpret_cast<const unsigned char*>(values);
  t.rows.push_back({"runs/a/itse", RowType::float64, 0, {bytes, bytes + sizeof values}});
  t.rows.push_back({"timeseries/a/q", RowType::float64, 0, {}});  // a row left NaN
  t.rows.push_back({"runs/a/status", RowType::status, 0, {static_cast<unsigned char>(id)}});
  return t;
}

class TrialJournalTest : public ::testing::Test {
 protected:
  std::string path = (std::filesystem::temp_directory_path() /
                      ("stewartlab-journal-test-" + std::to_string(::getpid()))).string();
  void TearDown() override { std::remove(path.c_str()); }

  void write_three() {
    JournalWriter writer = JournalWriter::create(path, {"s", "seed = 3\n", 3});
    for (std::int64_t id = 0; id < 3; ++id) writer.append(trial(id));
  }
  std::vector<JournalTrial> read_all(std::string* torn = nullptr) {
    JournalReader reader(path);
    EXPECT_EQ(reader.header().study, "s");
    EXPECT_EQ(reader.header().config, "seed = 3\n");
    EXPECT_EQ(reader.header().seed, 3u);
    std::vector<JournalTrial> out;
    for (JournalTrial t; reader.next(t);) out.push_back(t);
    if (torn) *torn = reader.torn();
    return out;
  }
};

TEST_F(TrialJournalTest, ReadsBackWhatWasAppended) {
  write_three();
  std::string torn;
  const auto trials = read_all(&torn);
  EXPECT_TRUE(torn.empty());
  ASSERT_EQ(trials.size(), 3u);
  for (std::int64_t id = 0; id < 3; ++id) {
    const JournalTrial expected = trial(id);
    EXPECT_EQ(trials[id].id, id);
    EXPECT_EQ(trials[id].keep_timeseries, expected.keep_timeseries);
    ASSERT_EQ(trials[id].rows.size(), expected.rows.size());
    for (std::size_t k = 0; k < expected.rows.size(); ++k) {
      EXPECT_EQ(trials[id].rows[k].dataset, expected.rows[k].dataset);
      EXPECT_EQ(trials[id].rows[k].type, expected.rows[k].type);
      EXPECT_EQ(trials[id].rows[k].bytes, expected.rows[k].bytes);
    }
  }
  EXPECT_EQ(journal_trial_count(path), 3);
}

TEST_F(TrialJournalTest, TornLastRecordIsIgnored) {
  write_three();
  for (std::uintmax_t cut : {1u, 7u, 9u}) {  // inside the payload, inside the frame
    write_three();
    std::filesystem::resize_file(path, std::filesystem::file_size(path) - cut);
    std::string torn;
    EXPECT_EQ(read_all(&torn).size(), 2u) << cut;
    EXPECT_NE(torn.find("torn"), std::string::npos) << torn;
  }
}

TEST_F(TrialJournalTest, DamagedLastRecordFailsItsCrc) {
  write_three();
  {
    std::fstream stream(path, std::ios::in | std::ios::out | std::ios::binary);
    stream.seekp(-3, std::ios::end);
    stream.put('\x7f');
  }
  std::string torn;
  EXPECT_EQ(read_all(&torn).size(), 2u);
  EXPECT_NE(torn.find("CRC-32"), std::string::npos) << torn;
}

TEST_F(TrialJournalTest, OtherFilesAreRefused) {
  std::ofstream(path) << "not a journal at all";
  EXPECT_THROW(JournalReader{path}, InputError);
  EXPECT_EQ(journal_trial_count(path), 0);
  EXPECT_THROW(JournalReader{path + ".missing"}, InputError);
}

}  // namespace
}  // namespace stewartlab
