#include "stewartlab/config/key_override.hpp"

#include <algorithm>
#include <cctype>

#include "stewartlab/error.hpp"

namespace stewartlab {
namespace {

// A one-key document "a.b.c = value" as its key parts and a pointer to its value (null when the
// document holds anything else: several keys, a table header, nothing).
toml::node* single_assignment(toml::table& doc, std::vector<std::string>& parts) {
  toml::node* node = &doc;
  while (toml::table* table = node->as_table()) {
    if (table->size() != 1) return nullptr;
    parts.emplace_back(table->begin()->first.str());
    node = &table->begin()->second;
  }
  return node;
}

bool bare_word(const std::string& text) {
  return !text.empty() && std::isalpha(static_cast<unsigned char>(text.front())) &&
         std::all_of(text.begin(), text.end(), [](unsigned char ch) {
           return std::isalnum(ch) || ch == '_' || ch == '-';
         });
}

bool has_line_break(const std::string& text) {
  return text.find_first_of("\r\n") != std::string::npos;
}

}  // namespace

std::vector<std::string> dotted_key_parts(const std::string& key, const std::string& where) {
  std::vector<std::string> parts;
  try {
    if (!has_line_break(key)) {
      toml::table doc = toml::parse(key + " = 0");
      const toml::node* value = single_assignment(doc, parts);
      if (!value || !value->is_integer()) parts.clear();
    }
  } catch (const toml::parse_error&) {
    parts.clear();
  }
  if (parts.empty()) {
    throw InputError(where + ": '" + key +
                     "' is not a dotted key (e.g. plant.friction or controllers.tsmc_prototype.k1)");
  }
  return parts;
}

void set_key(toml::table& table, const std::vector<std::string>& parts, toml::node&& value,
             const std::string& where) {
  toml::table* at = &table;
  std::string path;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    path += (path.empty() ? "" : ".") + parts[i];
    toml::node* next = at->get(parts[i]);
    if (!next) next = &at->insert(parts[i], toml::table{}).first->second;
    at = next->as_table();
    if (!at) throw InputError(where + ": '" + path + "' is a value, not a table");
  }
  at->insert_or_assign(parts.back(), std::move(value));
}

void apply_setting(toml::table& table, const std::string& assignment) {
  const std::string where = "--set " + assignment;
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || has_line_break(assignment)) {
    throw InputError(where + ": expected KEY=VALUE (e.g. --set plant.friction=500)");
  }
  // TOML's own syntax first; a bare word after '=' is a string (plant.type=plate).
  const std::string value_text = assignment.substr(equals + 1);
  std::string document = assignment;
  if (bare_word(value_text) && value_text != "true" && value_text != "false" &&
      value_text != "inf" && value_text != "nan") {
    document = assignment.substr(0, equals) + "= \"" + value_text + "\"";
  }
  // The key first, so that a parse error below is the value's.
  const std::vector<std::string> key = dotted_key_parts(assignment.substr(0, equals), where);
  if (key.front().find('.') != std::string::npos) {
    // No top-level key has a dot: quotes made "plant.friction" one key, not a dotted one.
    throw InputError(where + ": '" + assignment.substr(0, equals) +
                     "' is one key named with a dot (quotes make it one key); for key friction "
                     "of [plant] write the dotted key unquoted: plant.friction");
  }
  toml::table doc;
  try {
    doc = toml::parse(document, where);
  } catch (const toml::parse_error& err) {
    throw InputError(where + ": the value '" + value_text + "' is not a TOML value (" +
                     std::string(err.description()) +
                     "): give a number (50, 1e-3), an array ([0, 0, 2, 0, 0, 0]), true or false, "
                     "or text in double quotes (--set 'model=\"x.toml\"'; a bare word such as "
                     "plate is text too)");
  }
  std::vector<std::string> parts;
  toml::node* value = single_assignment(doc, parts);
  if (!value || parts.empty()) throw InputError(where + ": expected one KEY=VALUE");
  // Moved, not copied: toml++ keeps a node's source (the option) only when it moves.
  set_key(table, parts, std::move(*value), where);
}

}  // namespace stewartlab
