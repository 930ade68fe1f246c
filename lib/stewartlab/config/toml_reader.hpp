#pragma once
// Validated reading of TOML files (model and study files). A TomlReader wraps one table, knows
// the file and key path it came from, and remembers which keys were read so that a misspelt or
// unknown key is an error rather than silently ignored. Every number must be finite (TOML's nan
// and inf are refused for every key). Every error names file, line, key and what is allowed.
// Optionally it records every value it hands out, given or defaulted, into a "resolved" table: the
// fully resolved configuration that results files keep.
#include <toml++/toml.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stewartlab {

class TomlReader {
 public:
  // Parses a whole file; a syntax error throws InputError with line and column.
  static toml::table parse_file(const std::string& path);

  TomlReader(const toml::table& table, std::string source, std::string path = "",
             toml::table* resolved = nullptr);

  bool has(std::string_view key) const;
  // Whether the key holds a table (e.g. an inline table { dist = "normal", ... }).
  bool is_table(std::string_view key) const;
  // Whether the key holds an array (e.g. [min, max] rather than one number).
  bool is_array(std::string_view key) const;

  // A number (TOML integer or float), required.
  double number(std::string_view key);
  double number_or(std::string_view key, double fallback);
  // Numbers with a sign rule (finite, and > 0 or >= 0), required or with a fallback.
  double positive(std::string_view key);
  double positive_or(std::string_view key, double fallback);
  double non_negative(std::string_view key);
  double non_negative_or(std::string_view key, double fallback);
  // An array of exactly `count` numbers.
  std::vector<double> numbers(std::string_view key, std::size_t count);
  // `count` numbers given as an array or as one number for all; `fallback` when absent.
  std::vector<double> numbers_or_scalar(std::string_view key, std::size_t count,
                                        const std::vector<double>& fallback);
  // An array of `count` arrays of `inner` numbers each.
  std::vector<std::vector<double>> number_rows(std::string_view key, std::size_t count,
                                               std::size_t inner);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string fallback);
  std::int64_t integer_or(std::string_view key, std::int64_t fallback);
  bool boolean_or(std::string_view key, bool fallback);
  // A sub-table (required), or `section`: the sub-table if present, else an empty one, so that
  // every key of an optional section falls back to its default (and is recorded as such).
  TomlReader table(std::string_view key);
  TomlReader section(std::string_view key);
  // Names of the keys of this table in the file's order (for tables whose keys are names, e.g.
  // controllers).
  std::vector<std::string> keys() const;

  // Throws if the table holds a key that was never read.
  void reject_unknown_keys() const;

  // `value` (read from `key`), refused beyond `most` in magnitude (in `unit`).
  double bounded(std::string_view key, double value, double most, const char* unit) const;

  // Throws InputError "<file>:<line>: key '<path.key>': <message>".
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

 private:
  std::string key_path(std::string_view key) const;
  const toml::node& require(std::string_view key);
  const toml::node* find(std::string_view key);
  std::string location(const toml::node* node) const;
  template <class T>
  void record(std::string_view key, T&& value);
  // The node's value if it is a number (nothing otherwise); fails on nan and inf.
  std::optional<double> finite_number(std::string_view key, const toml::node& node) const;
  double require_sign(std::string_view key, double value, bool zero_allowed) const;

  const toml::table* table_;
  std::string source_;
  std::string path_;
  std::vector<std::string> read_;
  toml::table* resolved_;
};

}  // namespace stewartlab
