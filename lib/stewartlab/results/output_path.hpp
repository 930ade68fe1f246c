#pragma once
// Checks that a results file can be written at a path before anything is created: an invalid
// path is bad input (InputError, exit 2) with the reason, never a half-made file.
#include <string>
#include <vector>

namespace stewartlab {

// The path is not empty, not a directory, and its directory exists and is writable.
void validate_output_path(const std::string& path);

// Controller names become HDF5 group names: letters, digits, '_', '-', '.' (not first) and the
// '[', ']', '=', ',' and '+' of sweep variant names; at most 255 characters.
void validate_group_names(const std::vector<std::string>& names);

}  // namespace stewartlab
