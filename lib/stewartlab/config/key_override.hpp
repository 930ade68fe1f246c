#pragma once
// Setting one key of a study table by its dotted path ("plant.friction",
// "controllers.tsmc_prototype.k1"), as `--set KEY=VALUE` and the grid points of [sweep] do. The
// value goes into the table itself, so that the normal study reader validates and records it
// like a value written in the file. Keys follow TOML's dotted-key syntax (a part with a dot in
// it is quoted: controllers."my.law".k1) and are split by toml++'s own parser.
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace stewartlab {

// The parts of a dotted key; throws InputError naming `where` when `key` is not one.
std::vector<std::string> dotted_key_parts(const std::string& key, const std::string& where);

// Sets `parts` in `table` to `value`, making the tables on the way; throws InputError naming
// `where` when a part on the way holds a value rather than a table.
void set_key(toml::table& table, const std::vector<std::string>& parts, toml::node&& value,
             const std::string& where);

// Applies one `--set KEY=VALUE`: VALUE in TOML's value syntax (50, 1e-3, [0, 0, 2, 0, 0, 0],
// "plate", true), or a bare word taken as a string (--set plant.type=plate). The value keeps
// the assignment as its source, so that an error at it names the option ("--set ...").
void apply_setting(toml::table& table, const std::string& assignment);

}  // namespace stewartlab
