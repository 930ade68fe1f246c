#pragma once
// What a controller may be called. Its name names its group of the results file and its column
// of every table, so the rule is the study's, checked when a study file is read and again when a
// results file is made from any other source (the Python bindings, a program of its own).
#include <string>
#include <vector>

namespace stewartlab {

// Letters, digits, '_', '-', '.' (not first) and the '[', ']', '=', ',' and '+' of sweep
// variant names; 1 to 255 characters (HDF5's and most file systems' limit of one name).
// Throws InputError naming the first name that breaks the rule.
void validate_controller_names(const std::vector<std::string>& names);

}  // namespace stewartlab
