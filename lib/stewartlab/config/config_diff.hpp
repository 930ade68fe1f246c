#pragma once
// Comparing two resolved configurations (TOML text, as results files keep them), so that a
// refused --resume can say which keys differ.
#include <cstdint>
#include <string>
#include <vector>

#include "stewartlab/config/option_spelling.hpp"

namespace stewartlab {

// The dotted keys ("study.run.duration") at which the two TOML documents differ: a key present
// in one only, or with different values. Text that does not parse as TOML is reported as the
// single key "(the configuration is not TOML)".
std::vector<std::string> config_differences(const std::string& a, const std::string& b);

// Whether `wanted` differs from `stored` only in planning more trials (study.trials), with a
// sampling design whose trials depend on (seed, id) alone: a resume may then grow the file to
// the new count, equal to a study planned that large from the start. Not a Latin hypercube,
// whose strata depend on the planned count.
bool grows_study(const std::string& stored, const std::string& wanted);

// Why a results file at `path` holding `trials_in_file` trials, written with configuration
// `stored`, cannot be resumed with `wanted`: the differing keys, and what to do instead
// (--overwrite only when no trial would be lost), the options named as `spelling` spells them.
// When only the trial count differs, why it cannot grow (a Latin hypercube, or fewer trials).
std::string resume_refusal(const std::string& path, const std::string& stored,
                           const std::string& wanted, std::int64_t trials_in_file,
                           OptionSpelling spelling);

}  // namespace stewartlab
