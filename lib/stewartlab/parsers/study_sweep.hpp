#pragma once
// A study's [sweep]: grids over controller, plant and sensor keys, by dotted key as the study
// file writes them ("controllers.tsmc_prototype.k1" = [1000, 5000, 20000]). Each grid point is a
// variant that runs as a controller of its own on the same trials (paired): the cartesian
// product of the grids acting on a controller, its own keys and every plant or sensor key (a
// plant or sensor key makes a variant of every controller). Variants are named from their
// values, "tsmc_prototype[k1=1000,epsilon=0.001]" (keys below controllers.NAME by their rest,
// plant and sensor keys whole; numbers in their shortest round-trip form), and take the place of
// their controller in the study's order, in numeric order within the grid (first key slowest).
//
// Every grid point is validated by the normal study reader: the value is set in the study's
// table (config/key_override.hpp) and the table read again, so that an unknown key, a wrong type or
// a value out of the key's range is the reader's error, here prefixed with the [sweep] key.
#include <toml++/toml.h>

#include <functional>
#include <string>
#include <vector>

#include "stewartlab/parsers/study_file.hpp"

namespace stewartlab {

// One pass of the study reader over a whole study table: the study, reading the controllers
// `controllers` in that order (all, in the file's order, when empty), with its resolved
// configuration ({study, platform_model}) in `config` (StudySpec::resolved_config is left to
// the caller).
using StudyTableReader = std::function<LoadedStudy(
    const toml::table& table, const std::vector<std::string>& controllers, toml::table& config)>;

// Replaces the controllers of `base` (the study of `table` read without its sweep, with its
// configuration `config`) by the variants of `sweep` ([sweep] as written in `path`), each
// variant's group attributes base_controller, sweep_keys and sweep_values in its resolved
// table, and [sweep] in the configuration. A variant of swept plant or sensor keys carries the
// study as read with its values (ControllerSpec::setting). Throws InputError naming the key.
void apply_sweep(const toml::table& table, const toml::table& sweep, const std::string& path,
                 const StudyTableReader& read, LoadedStudy& base, toml::table& config);

// The controller a [sweep] or --set key acts on ("controllers.NAME...."), or "" for another key;
// throws InputError naming `where` when `key` is not a dotted key.
std::string swept_controller(const std::string& key, const std::string& where);

}  // namespace stewartlab
