#pragma once
// Joining the results files of a study's shards (`study --shard I/N`, runner/shard.hpp) into the
// file one process would have written for the whole study: the same datasets with the same
// values (wall times aside), trials in id order.
#include <cstdint>
#include <string>
#include <vector>

namespace stewartlab {

struct MergeReport {
  std::int64_t trials = 0;  // in the merged file
  std::int64_t shards = 0;
};

// Writes `out` from the files `shards` (any order). Throws InputError, naming the file, unless
// they are every shard 1/N .. N/N of one study, each exactly once and complete, with the same
// configuration (the differing keys are named). Refuses to replace `out` unless `overwrite`.
MergeReport merge_results(const std::string& out, const std::vector<std::string>& shards,
                          bool overwrite);

}  // namespace stewartlab
