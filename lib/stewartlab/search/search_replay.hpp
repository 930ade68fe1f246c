#pragma once
// The `stewartlab simulate` command that replays a search's worst point: the study as the
// search loaded it, then the --set options that fix the point (SearchBox::fixing_options).
#include <string>
#include <vector>

namespace stewartlab {

// How the search loaded its study: the study file's path as given, and the command line's
// overrides (empty: none).
struct SearchStudySource {
  std::string study_path;
  std::string model;
  std::string plant;
  std::vector<std::string> settings;  // --set KEY=VALUE, in order
};

// The command's words, "stewartlab" first, writing worst.h5.
std::vector<std::string> replay_command(const SearchStudySource& source,
                                        const std::string& controller,
                                        const std::vector<std::string>& fixing_options);

}  // namespace stewartlab
