#pragma once
// Checks that a results file can be written at a path before anything is created: an invalid
// path is bad input (InputError, exit 2) with the reason, never a half-made file.
#include <string>
#include <vector>

namespace stewartlab {

// The name a writer writes under: a final symbolic link is followed (also one whose target does
// not exist yet), so that the results file is made at the link's target, the link is left as it
// is, and every symbolic link to one file takes that file's lock (writer_lock.hpp).
std::string resolve_output_path(const std::string& path);

// The path is not empty; what it names, if anything, is a regular file with no other name (a
// hard link: a writer replaces the file under one name only, which would split the two, and
// the lock beside one name does not cover the other); its name leaves room for the writer's
// files beside it (kLongestOutputSuffix: a name of at most 243 bytes where the file system
// allows 255); its directory exists and is writable.
void validate_output_path(const std::string& path);

// The longest file name the writer's own files beside F.h5 add to it: "F.h5.journal.tmp".
constexpr const char* kLongestOutputSuffix = ".journal.tmp";

// Throws InputError when `out` is one of `inputs` (the same file, by device and inode, under
// any name): writing the results would destroy what the study reads.
void validate_not_an_input(const std::string& out, const std::vector<std::string>& inputs);

}  // namespace stewartlab
