#pragma once
// How a message names an option: as the command line spells it ("--noise-seeds -1",
// "--overwrite") or as a Python function's keyword ("noise_seeds=-1", "overwrite=True"). The
// caller, which knows which of the two it is, passes it down to every layer whose messages name
// the caller's options (the search's checks, the results file's refusals).
#include <string>

namespace stewartlab {

enum class OptionSpelling { command_line, python };

// The option whose keyword is `keyword` (run_search's: "noise_seeds"), with its value's text
// when one is given: "--noise-seeds -1" or "noise_seeds=-1"; "--resume" or "resume".
std::string option_text(OptionSpelling spelling, const std::string& keyword,
                        const std::string& value = "");

// A flag turned on, as the caller turns it on: "--overwrite" or "overwrite=True".
std::string flag_text(OptionSpelling spelling, const std::string& keyword);

}  // namespace stewartlab
