#pragma once
// The [requirements] table of a study file: one table per named requirement
// (sim/requirement.hpp; the syntax is in docs/reference/study-file.md).
#include <vector>

#include "stewartlab/config/toml_reader.hpp"
#include "stewartlab/sim/requirement.hpp"
#include "stewartlab/sim/closed_loop.hpp"

namespace stewartlab {

// Every requirement of `requirements`, in the file's order, checked against the run `run` (its
// duration, control rate and settling band). `has_pulse`: whether the study's runs have a force
// pulse (plant.disturbance or a drawn pulse), without which a recovery has nothing to follow.
// A bad one throws InputError naming its key.
std::vector<RequirementSpec> read_requirements(TomlReader requirements, const RunSpec& run,
                                               bool has_pulse);

}  // namespace stewartlab
