#include "stewartlab/study/controller_names.hpp"

#include "stewartlab/error.hpp"

namespace stewartlab {

void validate_controller_names(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    // Longer than a hand-written name may be: a sweep variant's name lists its values
    // (parsers/study_sweep.hpp), with '[', ']', '=', ',' and the '+' of an exponent.
    bool valid = !name.empty() && name.front() != '.' && name.size() <= 255;
    for (char ch : name) {
      const bool allowed = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                           (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' || ch == '.' ||
                           ch == '[' || ch == ']' || ch == '=' || ch == ',' || ch == '+';
      valid = valid && allowed;
    }
    if (!valid) {
      throw InputError("controller name \"" + name +
                       "\" cannot name a results group: use 1 to 255 letters, digits, '_', '-', "
                       "'.' (not first), '[', ']', '=', ',' or '+'");
    }
  }
}

}  // namespace stewartlab
