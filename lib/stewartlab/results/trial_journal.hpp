#pragma once
// The journal of finished trials beside a results file, "F.h5.journal" (docs/results-format.md,
// "The journal of finished trials"). HDF5 cannot be appended to safely by a process that may be
// killed inside a metadata flush; this file can: each finished trial is one record appended with
// a single write(2), framed by its length and a CRC-32, so that a record torn by a kill is
// detected and ignored. `--resume` rebuilds a damaged results file from it.
//
// A record holds the trial's row writes exactly as the results writer makes them (dataset path,
// element type, bytes), so every dataset the writer has, including ones added later, is
// journalled without a list of fields here.
#include <cstdint>
#include <cstdio>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace stewartlab {

constexpr int kJournalFormatVersion = 1;

// Element types of the results file's row datasets.
enum class RowType : std::uint8_t { int64 = 0, uint64 = 1, float64 = 2, status = 3, message = 4 };

// Bytes of one element of a type (status: an int8 enumeration; message: a 256-byte string).
std::size_t row_type_size(RowType type);

// One row of one dataset. `count` is how many leading elements of the row's second dimension
// `bytes` holds (0: the whole row); empty `bytes` only grows the dataset by a row (left NaN).
struct RowWrite {
  std::string dataset;  // path in the results file, e.g. "runs/tsmc/itse"
  RowType type = RowType::float64;
  std::uint64_t count = 0;
  std::vector<unsigned char> bytes;  // native (little-endian) layout of `type`
};

// Every row write of one trial, in the order the writer makes them (/trials/id last).
struct JournalTrial {
  std::int64_t id = 0;
  bool keep_timeseries = false;
  std::vector<RowWrite> rows;
};

// What the journal belongs to: a resume checks it against the study it continues.
struct JournalHeader {
  std::string study;
  std::string config;  // the resolved study and model, as the results file's `config`
  std::uint64_t seed = 0;
  // The shard its file holds (study --shard I/N), as the file's root attributes; count 0: the
  // whole study (also every journal written before shards were recorded in it).
  std::int64_t shard_index = 0, shard_count = 0;
};

std::string journal_path_for(const std::string& results_path);  // "F.h5.journal"

// Appends records to a new journal. Every failure throws std::runtime_error naming the file and
// the system's reason.
class JournalWriter {
 public:
  // Creates (truncates) `path` and writes its header record.
  static JournalWriter create(const std::string& path, const JournalHeader& header);

  JournalWriter() = default;
  JournalWriter(JournalWriter&& other) noexcept;
  JournalWriter& operator=(JournalWriter&& other) noexcept;
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  ~JournalWriter();

  // Takes the trial's rows: their bytes move into the record instead of being copied (a kept
  // trial's signals are megabytes).
  void append(JournalTrial trial);
  // The file was renamed (its temporary name onto the journal's): errors name it so.
  void renamed_to(std::string path) { path_ = std::move(path); }

 private:
  JournalWriter(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  // Frames and writes the record of `payload`.
  void write_record(const nlohmann::json& payload);
  int fd_ = -1;
  std::string path_;
};

// The one reader of the format: the header, then the trials one at a time. A torn or damaged
// record ends the journal there (a kill during its write); the records before it are whole.
class JournalReader {
 public:
  // Throws InputError when `path` is missing or not a stewartlab journal of this version.
  explicit JournalReader(const std::string& path);
  JournalReader(JournalReader&&) noexcept;
  ~JournalReader();

  const JournalHeader& header() const { return header_; }
  // The next whole trial; false at the end (or at a torn record: see torn()).
  bool next(JournalTrial& trial);
  // Why reading stopped before the end of the file (empty: it did not).
  const std::string& torn() const { return torn_; }

 private:
  bool next_payload(std::vector<std::uint8_t>& payload);
  std::string path_;
  std::FILE* stream_ = nullptr;
  std::uintmax_t size_ = 0;  // bytes: a record longer than what is left is torn
  JournalHeader header_;
  std::string torn_;
};

// Whole trials in a journal (0 when there is none or it is not one).
std::int64_t journal_trial_count(const std::string& path);

// The trials of a journal that a results file can be rebuilt from, in id order. A writer
// journals the ids first, first + step, ... in order, each once; a journal that was damaged or
// edited may repeat a record (the first is kept), hold two in another order (sorted here), or
// lack one: the trials after a missing one are left out, since a resume appends the missing
// trial and ids must increase (they run again, to the same numbers).
struct UsableJournal {
  std::vector<JournalTrial> trials;
  std::int64_t duplicates = 0;        // records of an id already read, ignored
  std::int64_t missing_id = -1;       // the first id missing (-1: none)
  std::int64_t after_missing = 0;     // trials left out after it
  // What was repaired, for a message ("" when the journal was in order).
  std::string repairs() const;
};
// Reads the rest of `reader`, whose trials are those of shard `shard_index`/`shard_count`
// (count 0: the whole study, ids 0, 1, ...; shard I/N: I - 1, I - 1 + N, ...).
UsableJournal usable_journal_trials(JournalReader& reader, std::int64_t shard_index,
                                    std::int64_t shard_count);
// The same, for the shard its header names.
UsableJournal usable_journal_trials(JournalReader& reader);

}  // namespace stewartlab
