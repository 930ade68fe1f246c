#include "stewartlab/results/results_merge.hpp"

#include <filesystem>
#include <map>

#include "stewartlab/config/config_diff.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/results/results_file.hpp"
#include "stewartlab/results/results_reader.hpp"

namespace stewartlab {
namespace {

struct ShardFile {
  std::string path;
  ResultsSummary summary;
  OpenedResults opened;
  ShardRecord shard;
  std::string config;
};

std::string shard_name(const ShardRecord& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

ShardFile open_shard(const std::string& path) {
  ShardFile f;
  f.path = path;
  f.summary = read_results_summary(path);  // verifies every checksum; refuses other versions
  f.opened = open_results_for_reading(path);
  f.shard = read_shard_record(f.opened.file.get());
  if (f.shard.count == 0) {
    throw InputError(path + ": not a shard's results file (it was not written by `stewartlab "
                            "study --shard I/N`)");
  }
  f.config = hdf5::get_string(f.opened.file.get(), "config");
  return f;
}

// Every refusal of the brief: other configurations, overlapping trials, a shard missing, a
// shard incomplete.
void check_shards(const std::vector<ShardFile>& files) {
  const ShardFile& first = files.front();
  std::map<std::int64_t, const ShardFile*> by_index;
  std::map<std::int64_t, const ShardFile*> by_trial;
  for (const ShardFile& f : files) {
    if (f.config != first.config) {
      throw InputError(f.path + " and " + first.path +
                       " are shards of different configurations (differing keys: " +
                       joined(config_differences(first.config, f.config)) +
                       "): merge the shards of one study");
    }
    if (f.shard.count != first.shard.count) {
      throw InputError(f.path + " is shard " + shard_name(f.shard) + " but " + first.path +
                       " is shard " + shard_name(first.shard) +
                       ": the shards of one study have the same N");
    }
    if (auto [it, fresh] = by_index.emplace(f.shard.index, &f); !fresh) {
      throw InputError(f.path + " and " + it->second->path + " are both shard " +
                       shard_name(f.shard) + ": their trials overlap; give each shard once");
    }
    for (const std::int64_t id : f.summary.trial_ids) {
      if (!(id % f.shard.count == f.shard.index - 1)) {
        throw InputError(f.path + " holds trial " + std::to_string(id) + ", which is not one of "
                         "shard " + shard_name(f.shard) + "'s");
      }
      if (auto [it, fresh] = by_trial.emplace(id, &f); !fresh) {
        throw InputError(f.path + " and " + it->second->path + " both hold trial " +
                         std::to_string(id) + ": their trials overlap");
      }
    }
  }
  for (std::int64_t i = 1; i <= first.shard.count; ++i) {
    if (!by_index.count(i)) {
      throw InputError("shard " + shard_name({i, first.shard.count}) +
                       " is missing (run `stewartlab study ... --shard " +
                       shard_name({i, first.shard.count}) + "` and give its file too)");
    }
  }
  for (const ShardFile& f : files) {
    if (!f.summary.complete) {
      throw InputError(f.path + " (shard " + shard_name(f.shard) + ") is incomplete: it holds " +
                       std::to_string(f.summary.trial_ids.size()) + " of its " +
                       std::to_string(f.summary.trials_planned) +
                       " trials; complete it with `stewartlab study ... --shard " +
                       shard_name(f.shard) + " --resume`");
    }
  }
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec);
}

}  // namespace

MergeReport merge_results(const std::string& out, const std::vector<std::string>& shards,
                          bool overwrite, OptionSpelling spelling, const std::atomic<bool>* stop) {
  if (shards.empty()) throw InputError("no shard files to merge");
  std::vector<ShardFile> files;
  for (const std::string& path : shards) {
    if (same_file(path, out)) {
      throw InputError(out + " is one of the shards: write the merged file elsewhere");
    }
    files.push_back(open_shard(path));
  }
  check_shards(files);
  const std::int64_t n = files.front().shard.count;
  std::vector<const ShardFile*> by_index(static_cast<std::size_t>(n));
  for (const ShardFile& f : files) by_index[static_cast<std::size_t>(f.shard.index - 1)] = &f;

  // The whole study's header: the shards' with every shard's trials planned.
  ResultsHeader header = read_results_header(files.front().opened, files.front().path);
  header.trials = 0;
  header.timeseries_trials = 0;
  for (const ShardFile& f : files) {
    const ResultsHeader h = read_results_header(f.opened, f.path);
    header.trials += h.trials;
    header.timeseries_trials += h.timeseries_trials;
  }
  header.shard = {};
  ResultsFile merged = ResultsFile::create(out, header, overwrite, spelling, /*resumable=*/false);
  // Trial id goes to shard id % N, where it is the (id / N)-th row; the first rows keep signals.
  for (std::int64_t id = 0; id < header.trials; ++id) {
    if (stop && stop->load()) {
      MergeReport report{id, n, true, false};
      report.removed = merged.discard();
      return report;
    }
    const ShardFile& f = *by_index[static_cast<std::size_t>(id % n)];
    const std::int64_t row = id / n;
    if (f.summary.trial_ids.at(static_cast<std::size_t>(row)) != id) {
      throw InputError(f.path + ": trial " + std::to_string(id) + " is not its row " +
                       std::to_string(row) + " (rows out of order)");
    }
    const bool signals = row < f.summary.timeseries_trials;
    merged.append_copy(f.opened, id, row, signals ? row : -1);
  }
  merged.close();
  return {header.trials, n, false, false};
}

}  // namespace stewartlab
