#pragma once
// Joining the results files of a study's shards (`study --shard I/N`, runner/shard.hpp) into the
// file one process would have written for the whole study: the same datasets with the same
// values (wall times aside), trials in id order.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "stewartlab/config/option_spelling.hpp"

namespace stewartlab {

struct MergeReport {
  std::int64_t trials = 0;  // in the merged file (when stopped: copied before the stop)
  std::int64_t shards = 0;
  bool stopped = false;  // `stop` was set: the merge ended part way
  bool removed = false;  // stopped: the partial file was removed (false: none was on the path)
};

// Writes `out` from the files `shards` (any order). Throws InputError, naming the file, unless
// they are every shard 1/N .. N/N of one study, each exactly once and complete, with the same
// configuration (the differing keys are named). Refuses to replace `out` unless `overwrite`
// (naming it as `spelling` spells it). When `stop` is set (a signal), stops between trials and
// removes the partial file: a merge has no --resume, and merging again is quick.
MergeReport merge_results(const std::string& out, const std::vector<std::string>& shards,
                          bool overwrite, OptionSpelling spelling,
                          const std::atomic<bool>* stop = nullptr);

}  // namespace stewartlab
