#include "option_spelling.hpp"

#include <algorithm>

namespace stewartlab {

std::string option_text(OptionSpelling spelling, const std::string& keyword,
                        const std::string& value) {
  if (spelling == OptionSpelling::python) return value.empty() ? keyword : keyword + "=" + value;
  std::string name = "--" + keyword;
  std::replace(name.begin(), name.end(), '_', '-');
  return value.empty() ? name : name + " " + value;
}

std::string flag_text(OptionSpelling spelling, const std::string& keyword) {
  return spelling == OptionSpelling::python ? keyword + "=True" : option_text(spelling, keyword);
}

}  // namespace stewartlab
