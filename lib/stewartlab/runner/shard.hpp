#pragma once
// A shard of a study (`study --shard I/N`): the trials whose id % N == I - 1, interleaved so that
// every shard gets a like mix of trials (the first trials, which keep their signals, too). Its
// results file holds those trials alone and records I and N (attributes shard_index,
// shard_count); `stewartlab merge` joins the N files into the file one process would write.
#include <cstdint>
#include <optional>
#include <string>

#include "stewartlab/config/option_spelling.hpp"

namespace stewartlab {

struct Shard {
  std::int64_t index = 1;  // I: 1 .. count
  std::int64_t count = 1;  // N

  bool holds(std::int64_t id) const { return id % count == index - 1; }
  // How many of the ids 0 .. n-1 the shard holds.
  std::int64_t trials_among(std::int64_t n) const {
    return n >= index ? (n - index) / count + 1 : 0;
  }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Parses "I/N" (1 <= I <= N); throws InputError naming `option` and the rule.
Shard parse_shard(const std::string& text, const std::string& option = "--shard");

// Throws InputError unless the results file at `path` (which exists) was written as `shard`
// (none: the whole study): --resume of a shard's file needs the same --shard. A file that cannot
// be read is left to --resume to report. The message names the shard option as `spelling` does.
void check_resume_shard(const std::string& path, const std::optional<Shard>& shard,
                        OptionSpelling spelling);

}  // namespace stewartlab
