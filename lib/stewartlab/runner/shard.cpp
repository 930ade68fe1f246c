#include "stewartlab/runner/shard.hpp"

#include <charconv>

#include "stewartlab/error.hpp"
#include "stewartlab/results/results_file.hpp"

namespace stewartlab {

Shard parse_shard(const std::string& text, const std::string& option) {
  const auto slash = text.find('/');
  Shard s;
  auto number = [&](std::size_t from, std::size_t to, std::int64_t& out) {
    const char* first = text.data() + from;
    const char* last = text.data() + to;
    const auto [end, err] = std::from_chars(first, last, out);
    return err == std::errc() && end == last && first != last;
  };
  if (slash == std::string::npos || !number(0, slash, s.index) ||
      !number(slash + 1, text.size(), s.count) || s.count < 1 || s.index < 1 ||
      s.index > s.count) {
    throw InputError(option + " '" + text +
                     "': expected I/N with 1 <= I <= N (shard I of N, e.g. 1/4)");
  }
  return s;
}

void check_resume_shard(const std::string& path, const std::optional<Shard>& shard,
                        OptionSpelling spelling) {
  ShardRecord stored;
  try {
    stored = read_shard_record(path);
  } catch (const std::exception&) {
    return;  // not readable: --resume says why
  }
  const ShardRecord wanted = shard ? ShardRecord{shard->index, shard->count} : ShardRecord{};
  if (stored.index == wanted.index && stored.count == wanted.count) return;
  auto name = [spelling](const ShardRecord& r) {
    return r.count == 0 ? std::string("no shard (the whole study)")
                        : option_text(spelling, "shard",
                                      std::to_string(r.index) + "/" + std::to_string(r.count));
  };
  throw InputError(path + " was written with " + name(stored) + ", this run asks for " +
                   name(wanted) + ": resume it with the same " + option_text(spelling, "shard"));
}

}  // namespace stewartlab
