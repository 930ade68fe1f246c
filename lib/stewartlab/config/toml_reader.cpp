#include "stewartlab/config/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "stewartlab/error.hpp"

namespace stewartlab {

toml::table TomlReader::parse_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path + ": is a directory, not a TOML file");
  }
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& err) {
    std::ostringstream msg;
    const auto& where = err.source().begin;
    msg << path;
    if (where.line > 0) msg << ":" << where.line << ":" << where.column;
    msg << ": " << err.description();
    throw InputError(msg.str());
  }
}

TomlReader::TomlReader(const toml::table& table, std::string source, std::string path,
                       toml::table* resolved)
    : table_(&table), source_(std::move(source)), path_(std::move(path)), resolved_(resolved) {}

template <class T>
void TomlReader::record(std::string_view key, T&& value) {
  if (resolved_) resolved_->insert_or_assign(key, std::forward<T>(value));
}

namespace {
toml::array to_array(const std::vector<double>& values) {
  toml::array array;
  for (double v : values) array.push_back(v);
  return array;
}
}  // namespace

std::string TomlReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string TomlReader::location(const toml::node* node) const {
  // A node knows its own file: in a study that extends another, it may be the base's.
  const auto& origin = node ? node->source().path : table_->source().path;
  // A value given on the command line (config/key_override.hpp) is named by its option.
  if (node && origin && origin->rfind("--set ", 0) == 0) return *origin + " (on " + source_ + ")";
  const std::string file = origin && !origin->empty() ? *origin : source_;
  std::string where = file;
  const auto line = node ? node->source().begin.line : table_->source().begin.line;
  if (line > 0) where += ":" + std::to_string(line);
  // Name the file being read too, which is the one to change (e.g. to replace the table).
  if (file != source_) where += " (inherited by " + source_ + ")";
  return where;
}

void TomlReader::fail(std::string_view key, const std::string& message) const {
  const toml::node* node = table_->get(key);
  throw InputError(location(node) + ": key '" + key_path(key) + "': " + message);
}

double TomlReader::bounded(std::string_view key, double value, double most,
                           const char* unit) const {
  if (!(std::abs(value) <= most)) {
    std::ostringstream msg;
    msg << "must be at most " << most << " " << unit << " in magnitude, got " << value;
    fail(key, msg.str());
  }
  return value;
}

bool TomlReader::has(std::string_view key) const { return table_->contains(key); }

bool TomlReader::is_table(std::string_view key) const {
  const toml::node* node = table_->get(key);
  return node && node->is_table();
}

bool TomlReader::is_array(std::string_view key) const {
  const toml::node* node = table_->get(key);
  return node && node->is_array();
}

const toml::node* TomlReader::find(std::string_view key) {
  const toml::node* node = table_->get(key);
  if (node && std::find(read_.begin(), read_.end(), key) == read_.end()) {
    read_.emplace_back(key);
  }
  return node;
}

const toml::node& TomlReader::require(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) throw InputError(location(nullptr) + ": missing key '" + key_path(key) + "'");
  return *node;
}

namespace {
std::optional<double> as_number(const toml::node& node) {
  if (auto v = node.as_floating_point()) return v->get();
  if (auto v = node.as_integer()) return static_cast<double>(v->get());
  return std::nullopt;
}

const char* type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    default:
      return "a date or time";
  }
}
}  // namespace

std::optional<double> TomlReader::finite_number(std::string_view key,
                                                const toml::node& node) const {
  auto v = as_number(node);
  if (v && !std::isfinite(*v)) {
    std::ostringstream msg;
    msg << "must be a finite number, got " << *v;
    fail(key, msg.str());
  }
  return v;
}

double TomlReader::number(std::string_view key) {
  const toml::node& node = require(key);
  auto v = finite_number(key, node);
  if (!v) fail(key, std::string("must be a number, got ") + type_name(node));
  record(key, *v);
  return *v;
}

double TomlReader::number_or(std::string_view key, double fallback) {
  if (has(key)) return number(key);
  record(key, fallback);
  return fallback;
}

double TomlReader::require_sign(std::string_view key, double value, bool zero_allowed) const {
  const bool ok = std::isfinite(value) && (zero_allowed ? value >= 0.0 : value > 0.0);
  if (!ok) {
    std::ostringstream msg;
    msg << (zero_allowed ? "must be a number >= 0" : "must be a positive number") << ", got "
        << value;
    fail(key, msg.str());
  }
  return value;
}

double TomlReader::positive(std::string_view key) { return require_sign(key, number(key), false); }

double TomlReader::positive_or(std::string_view key, double fallback) {
  return require_sign(key, number_or(key, fallback), false);
}

double TomlReader::non_negative(std::string_view key) {
  return require_sign(key, number(key), true);
}

double TomlReader::non_negative_or(std::string_view key, double fallback) {
  return require_sign(key, number_or(key, fallback), true);
}

std::vector<double> TomlReader::numbers(std::string_view key, std::size_t count) {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  if (!array)
    fail(key, std::string("must be an array of ") + std::to_string(count) + " numbers, got " +
                  type_name(node));
  if (array->size() != count) {
    fail(key,
         "must have " + std::to_string(count) + " numbers, got " + std::to_string(array->size()));
  }
  std::vector<double> values;
  values.reserve(count);
  for (const toml::node& element : *array) {
    auto v = finite_number(key, element);
    if (!v) fail(key, std::string("must hold numbers only, found ") + type_name(element));
    values.push_back(*v);
  }
  record(key, to_array(values));
  return values;
}

std::vector<double> TomlReader::numbers_or_scalar(std::string_view key, std::size_t count,
                                                  const std::vector<double>& fallback) {
  std::vector<double> values = fallback;
  if (has(key)) {
    const toml::node& node = require(key);
    if (auto v = finite_number(key, node)) {
      values.assign(count, *v);
    } else if (node.is_array()) {
      return numbers(key, count);
    } else {
      fail(key, "must be a number or an array of " + std::to_string(count) + " numbers, got " +
                    type_name(node));
    }
  }
  record(key, to_array(values));
  return values;
}

std::vector<std::vector<double>> TomlReader::number_rows(std::string_view key, std::size_t count,
                                                         std::size_t inner) {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  const std::string shape =
      std::to_string(count) + " arrays of " + std::to_string(inner) + " numbers";
  if (!array || array->size() != count) fail(key, "must be " + shape);
  std::vector<std::vector<double>> rows;
  for (const toml::node& row_node : *array) {
    const toml::array* row = row_node.as_array();
    if (!row || row->size() != inner) fail(key, "must be " + shape);
    std::vector<double>& values = rows.emplace_back();
    for (const toml::node& element : *row) {
      auto v = finite_number(key, element);
      if (!v) fail(key, "must be " + shape + ", found " + type_name(element));
      values.push_back(*v);
    }
  }
  if (resolved_) {
    toml::array array;
    for (const auto& row : rows) array.push_back(to_array(row));
    record(key, std::move(array));
  }
  return rows;
}

std::string TomlReader::string(std::string_view key) {
  const toml::node& node = require(key);
  auto v = node.as_string();
  if (!v) fail(key, std::string("must be a string, got ") + type_name(node));
  record(key, v->get());
  return v->get();
}

std::string TomlReader::string_or(std::string_view key, std::string fallback) {
  if (has(key)) return string(key);
  record(key, fallback);
  return fallback;
}

std::vector<std::string> TomlReader::strings_if_given(std::string_view key) {
  std::vector<std::string> values;
  if (!has(key)) return values;
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  if (!array) fail(key, std::string("must be an array of strings, got ") + type_name(node));
  toml::array recorded;
  for (const toml::node& element : *array) {
    auto v = element.as_string();
    if (!v) fail(key, std::string("must hold strings only, found ") + type_name(element));
    values.push_back(v->get());
    recorded.push_back(v->get());
  }
  record(key, std::move(recorded));
  return values;
}

std::vector<std::string> TomlReader::strings_or(std::string_view key,
                                               std::vector<std::string> fallback) {
  if (has(key)) {
    std::vector<std::string> given = strings_if_given(key);
    if (given.empty()) fail(key, "must be a non-empty array of strings, got an empty array");
    return given;
  }
  toml::array recorded;
  for (const std::string& text : fallback) recorded.push_back(text);
  record(key, std::move(recorded));
  return fallback;
}

std::int64_t TomlReader::integer_or(std::string_view key, std::int64_t fallback) {
  std::int64_t value = fallback;
  if (has(key)) {
    const toml::node& node = require(key);
    auto v = node.as_integer();
    if (!v) fail(key, std::string("must be an integer, got ") + type_name(node));
    value = v->get();
  }
  record(key, value);
  return value;
}

bool TomlReader::boolean_or(std::string_view key, bool fallback) {
  bool value = fallback;
  if (has(key)) {
    const toml::node& node = require(key);
    auto v = node.as_boolean();
    if (!v) fail(key, std::string("must be true or false, got ") + type_name(node));
    value = v->get();
  }
  record(key, value);
  return value;
}

TomlReader TomlReader::table(std::string_view key) {
  const toml::node& node = require(key);
  const toml::table* sub = node.as_table();
  if (!sub) fail(key, std::string("must be a table, got ") + type_name(node));
  toml::table* resolved_sub = nullptr;
  if (resolved_) {
    auto [it, inserted] = resolved_->insert(key, toml::table{});
    resolved_sub = it->second.as_table();
  }
  return TomlReader(*sub, source_, key_path(key), resolved_sub);
}

TomlReader TomlReader::section(std::string_view key) {
  if (has(key)) return table(key);
  static const toml::table empty;
  toml::table* resolved_sub = nullptr;
  if (resolved_) {
    auto [it, inserted] = resolved_->insert(key, toml::table{});
    resolved_sub = it->second.as_table();
  }
  return TomlReader(empty, source_, key_path(key), resolved_sub);
}

std::vector<std::string> TomlReader::keys() const {
  // toml++ keeps keys sorted by name; the file's order is the keys' positions in it.
  std::vector<std::pair<toml::source_position, std::string>> keys;
  for (const auto& [key, node] : *table_) keys.emplace_back(key.source().begin, key.str());
  std::stable_sort(keys.begin(), keys.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> names;
  for (auto& [position, name] : keys) names.push_back(std::move(name));
  return names;
}

void TomlReader::reject_unknown_keys() const {
  for (const auto& [key, node] : *table_) {
    if (std::find(read_.begin(), read_.end(), key.str()) == read_.end()) {
      throw InputError(location(&node) + ": unknown key '" + key_path(key.str()) + "'");
    }
  }
}

}  // namespace stewartlab
