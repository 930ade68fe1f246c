#pragma once
// The options by which `study`, `simulate` and `search` replace a study's model, plant and keys
// (--model, --plant, --set), declared and read in one place so that the three mean the same.
#include <boost/program_options.hpp>

#include "stewartlab/parsers/study_file.hpp"

namespace stewartlab::cli {

void add_study_override_options(boost::program_options::options_description& options);

// The values given; --set values are appended to overrides.settings, after any the command put
// there first (so that the user's win).
void read_study_override_options(const boost::program_options::variables_map& vm,
                                 StudyOverrides& overrides);

}  // namespace stewartlab::cli
