#pragma once
// Comparing two resolved configurations (TOML text, as results files keep them), so that a
// refused --resume can say which keys differ.
#include <cstdint>
#include <string>
#include <vector>

namespace stewartlab {

// The dotted keys ("study.run.duration") at which the two TOML documents differ: a key present
// in one only, or with different values. Text that does not parse as TOML is reported as the
// single key "(the configuration is not TOML)".
std::vector<std::string> config_differences(const std::string& a, const std::string& b);

// Why a results file at `path` holding `trials_in_file` trials, written with configuration
// `stored`, cannot be resumed with `wanted`: the differing keys, and what to do instead
// (--overwrite only when no trial would be lost).
std::string resume_refusal(const std::string& path, const std::string& stored,
                           const std::string& wanted, std::int64_t trials_in_file);

}  // namespace stewartlab
