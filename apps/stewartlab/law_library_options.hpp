#pragma once
// The options that bring laws from outside the program into a command (laws/law_libraries.hpp):
// --plugin LIB.so and --python-law FILE.py, repeatable, for `study`, `simulate` and `laws`.
#include <boost/program_options.hpp>

#include "stewartlab/parsers/study_file.hpp"

namespace stewartlab::cli {

void add_law_library_options(boost::program_options::options_description& options);

// The files given, for load_study (which loads them with the study's own).
void read_law_library_options(const boost::program_options::variables_map& vm,
                              StudyOverrides& overrides);

// Loads the files given (for a command that reads no study: `laws`).
void load_law_library_options(const boost::program_options::variables_map& vm);

}  // namespace stewartlab::cli
