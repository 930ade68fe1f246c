#pragma once
// What a path names when it is not a regular file. Results files, journals and lock files are
// regular files: opening a FIFO blocks until someone writes into it, and a writer that renames
// its file onto a device node's name replaces the node (as root: /dev/null).
#include <string>

namespace stewartlab {

// "a directory", "a FIFO", "a character device", "a block device", "a socket" or "not a regular
// file" for what `path` names (a symbolic link followed); empty when it is a regular file or
// does not exist.
std::string special_file_kind(const std::string& path);

// Throws InputError "PATH: is a FIFO, not a regular file (WHAT)" when special_file_kind(path)
// is not empty.
void require_regular_file(const std::string& path, const std::string& what);

}  // namespace stewartlab
