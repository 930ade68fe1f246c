#include "stewartlab/results/trial_journal.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "stewartlab/error.hpp"
#include "stewartlab/results/file_kind.hpp"
#include "stewartlab/results/gathered_write.hpp"

namespace stewartlab {
namespace {

using nlohmann::json;

constexpr const char* kJournalFormatName = "stewartlab-journal";
constexpr std::size_t kFrameBytes = 8;             // payload length, then its CRC-32

std::uint32_t crc32_of(const std::uint8_t* payload, std::size_t size) {
  return static_cast<std::uint32_t>(
      crc32(crc32(0L, Z_NULL, 0), payload, static_cast<uInt>(size)));
}

void put_u32(unsigned char* at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) at[k] = static_cast<unsigned char>(v >> (8 * k));
}

std::uint32_t get_u32(const unsigned char* at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(at[k]) << (8 * k);
  return v;
}

// The record of `j`: kFrameBytes left for the frame, then its CBOR, whose binary values (a
// trial's rows) are written from where `j` holds them, not copied (`j` must outlive the record).
void encode_record(const json& j, GatheredWrite& record) {
  const auto keep_binaries = [&](const json& value, const auto& self) -> void {
    if (value.is_binary()) {
      record.keep_in_place(value.get_binary().data(), value.get_binary().size());
    }
    if (value.is_structured()) {
      for (const json& item : value) self(item, self);
    }
  };
  keep_binaries(j, keep_binaries);
  std::ostream stream(&record);
  json::to_cbor(j, stream);
}

}  // namespace

std::size_t row_type_size(RowType type) {
  switch (type) {
    case RowType::status:
      return 1;
    case RowType::message:
      return 256;
    default:
      return 8;
  }
}

std::string journal_path_for(const std::string& results_path) {
  return results_path + ".journal";
}

// --- writing ---------------------------------------------------------------------------------

JournalWriter JournalWriter::create(const std::string& path, const JournalHeader& header) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(path + ": creating the journal failed: " + std::strerror(errno));
  }
  JournalWriter writer(fd, path);
  json head{{"format", kJournalFormatName},
            {"format_version", kJournalFormatVersion},
            {"study", header.study},
            {"config", header.config},
            {"seed", header.seed}};
  if (header.shard_count > 0) {
    head["shard_index"] = header.shard_index;
    head["shard_count"] = header.shard_count;
  }
  writer.write_record(head);
  return writer;
}

JournalWriter::JournalWriter(JournalWriter&& other) noexcept
    : fd_(other.fd_), path_(std::move(other.path_)) {
  other.fd_ = -1;
}

JournalWriter& JournalWriter::operator=(JournalWriter&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    path_ = std::move(other.path_);
    other.fd_ = -1;
  }
  return *this;
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::append(JournalTrial trial) {
  json rows = json::array();
  for (RowWrite& r : trial.rows) {
    rows.push_back(json::array({std::move(r.dataset), static_cast<int>(r.type), r.count,
                                json::binary(std::move(r.bytes))}));
  }
  write_record(json{
      {"trial", trial.id}, {"keep_timeseries", trial.keep_timeseries}, {"rows", std::move(rows)}});
}

// One writev(2) of frame and payload (more only past IOV_MAX pieces or after a short write), so
// that a kill leaves the record whole or a torn tail (which the reader detects by its length or
// CRC). No fsync: a killed process loses nothing the kernel already has, and the results file is
// not synced either (a power loss is out of scope).
void JournalWriter::write_record(const json& payload) {
  GatheredWrite record(kFrameBytes);
  encode_record(payload, record);
  put_u32(record.head(), static_cast<std::uint32_t>(record.size() - kFrameBytes));
  put_u32(record.head() + 4, record.crc32_after(kFrameBytes));
  record.write_to(fd_, path_ + ": writing the journal failed");
}

// --- reading ---------------------------------------------------------------------------------

JournalReader::JournalReader(const std::string& path) : path_(path) {
  require_regular_file(path, "a journal is one");  // fopen would wait forever on a FIFO
  stream_ = std::fopen(path.c_str(), "rb");
  if (!stream_) throw InputError(path + ": cannot open the journal: " + std::strerror(errno));
  std::error_code ec;
  size_ = std::filesystem::file_size(path, ec);
  std::vector<std::uint8_t> payload;
  json head;
  if (next_payload(payload)) head = json::from_cbor(payload, true, false);
  if (!head.is_object() || head.value("format", std::string()) != kJournalFormatName) {
    throw InputError(path + ": not a stewartlab journal of finished trials" +
                     (torn_.empty() ? "" : " (" + torn_ + ")"));
  }
  const int version = head.value("format_version", 0);
  if (version != kJournalFormatVersion) {
    throw InputError(path + ": journal format version " + std::to_string(version) +
                     "; this stewartlab reads version " + std::to_string(kJournalFormatVersion));
  }
  try {
    header_.study = head.at("study").get<std::string>();
    header_.config = head.at("config").get<std::string>();
    header_.seed = head.at("seed").get<std::uint64_t>();
    header_.shard_index = head.value("shard_index", std::int64_t{0});
    header_.shard_count = head.value("shard_count", std::int64_t{0});
    if (header_.shard_count < 0 ||
        (header_.shard_count > 0 &&
         (header_.shard_index < 1 || header_.shard_index > header_.shard_count))) {
      throw InputError(path + ": damaged journal header: shard " +
                       std::to_string(header_.shard_index) + "/" +
                       std::to_string(header_.shard_count));
    }
  } catch (const json::exception& err) {
    throw InputError(path + ": damaged journal header: " + err.what());
  }
}

JournalReader::JournalReader(JournalReader&& other) noexcept
    : path_(std::move(other.path_)),
      stream_(other.stream_),
      size_(other.size_),
      header_(std::move(other.header_)),
      torn_(std::move(other.torn_)) {
  other.stream_ = nullptr;
}

JournalReader::~JournalReader() {
  if (stream_) std::fclose(stream_);
}

bool JournalReader::next_payload(std::vector<std::uint8_t>& payload) {
  if (!torn_.empty()) return false;
  std::array<unsigned char, kFrameBytes> frame{};
  const std::size_t got = std::fread(frame.data(), 1, frame.size(), stream_);
  if (got == 0) return false;  // the end
  const std::uint32_t length = got == frame.size() ? get_u32(frame.data()) : 0;
  // A length past the end of the file is a torn (or damaged) frame, not a reason to allocate it.
  const long at = std::ftell(stream_);
  const std::uintmax_t left = at < 0 ? 0 : size_ - std::min<std::uintmax_t>(size_, at);
  if (got < frame.size() || length > left) {
    torn_ = "a torn record frame at its end";
    return false;
  }
  payload.resize(length);
  if (std::fread(payload.data(), 1, length, stream_) != length) {
    torn_ = "a torn record at its end";
    return false;
  }
  if (crc32_of(payload.data(), payload.size()) != get_u32(frame.data() + 4)) {
    torn_ = "a record whose CRC-32 does not match";
    return false;
  }
  return true;
}

bool JournalReader::next(JournalTrial& trial) {
  std::vector<std::uint8_t> payload;
  if (!next_payload(payload)) return false;
  try {
    const json record = json::from_cbor(payload);
    JournalTrial t;
    t.id = record.at("trial").get<std::int64_t>();
    t.keep_timeseries = record.at("keep_timeseries").get<bool>();
    for (const json& row : record.at("rows")) {
      RowWrite r;
      r.dataset = row.at(0).get<std::string>();
      const int type = row.at(1).get<int>();
      if (type < 0 || type > static_cast<int>(RowType::message)) {
        throw std::runtime_error("unknown element type " + std::to_string(type));
      }
      r.type = static_cast<RowType>(type);
      r.count = row.at(2).get<std::uint64_t>();
      const auto& bytes = row.at(3).get_binary();
      r.bytes.assign(bytes.begin(), bytes.end());
      if (r.bytes.size() % row_type_size(r.type) != 0) {
        throw std::runtime_error(r.dataset + ": a partial element");
      }
      t.rows.push_back(std::move(r));
    }
    trial = std::move(t);
    return true;
  } catch (const std::exception& err) {
    // The CRC matched, so this is a writer's bug or a foreign file, not a torn write: say so.
    throw InputError(path_ + ": a journal record that does not decode: " + err.what());
  }
}

std::int64_t journal_trial_count(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return 0;
  std::int64_t n = 0;
  try {
    JournalReader reader(path);
    for (JournalTrial t; reader.next(t);) ++n;
  } catch (const InputError&) {
    // Not a journal (0), or a record that does not decode: the trials before it.
  }
  return n;
}

}  // namespace stewartlab

namespace stewartlab {

UsableJournal usable_journal_trials(JournalReader& reader) {
  return usable_journal_trials(reader, reader.header().shard_index, reader.header().shard_count);
}

UsableJournal usable_journal_trials(JournalReader& reader, std::int64_t shard_index,
                                    std::int64_t shard_count) {
  UsableJournal usable;
  std::vector<JournalTrial> all;
  for (JournalTrial t; reader.next(t);) all.push_back(std::move(t));
  std::stable_sort(all.begin(), all.end(),
                   [](const JournalTrial& a, const JournalTrial& b) { return a.id < b.id; });
  const std::int64_t step = shard_count > 0 ? shard_count : 1;
  std::int64_t expected = shard_count > 0 ? shard_index - 1 : 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (!usable.trials.empty() && all[k].id == usable.trials.back().id) {
      ++usable.duplicates;
    } else if (usable.missing_id >= 0) {
      ++usable.after_missing;
    } else if (all[k].id != expected) {
      usable.missing_id = expected;
      ++usable.after_missing;
    } else {
      usable.trials.push_back(std::move(all[k]));
      expected += step;
    }
  }
  return usable;
}

std::string UsableJournal::repairs() const {
  std::string out;
  if (duplicates > 0) out = "ignored " + std::to_string(duplicates) + " repeated record(s)";
  if (missing_id >= 0) {
    out += (out.empty() ? "" : "; ") + std::string("trial ") + std::to_string(missing_id) +
           " is missing: left out the " + std::to_string(after_missing) +
           " trial(s) after it, which run again";
  }
  return out;
}

}  // namespace stewartlab
