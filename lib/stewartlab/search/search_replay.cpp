#include "search_replay.hpp"

namespace stewartlab {

std::vector<std::string> replay_command(const SearchStudySource& source,
                                        const std::string& controller,
                                        const std::vector<std::string>& fixing_options) {
  std::vector<std::string> words{"stewartlab",      "simulate",     "--study",
                                 source.study_path, "--controller", controller};
  if (!source.model.empty()) words.insert(words.end(), {"--model", source.model});
  if (!source.plant.empty()) words.insert(words.end(), {"--plant", source.plant});
  for (const auto& s : source.settings) words.insert(words.end(), {"--set", s});
  for (const auto& s : fixing_options) words.insert(words.end(), {"--set", s});
  words.insert(words.end(), {"--out", "worst.h5"});
  return words;
}

}  // namespace stewartlab
