#pragma once
// Reading the parameter groups that several laws share, from a law's study-file table: the
// terminal sliding mode (tsmc_prototype, ctsmc) and the robust term v (tsmc_prototype,
// robust_nonlinear). Defaults are the parameter structs' own.
#include <vector>

#include "stewartlab/control/nominal_feedforward.hpp"
#include "stewartlab/control/robust_term.hpp"
#include "stewartlab/control/tsm_error.hpp"
#include "stewartlab/config/toml_reader.hpp"
#include "stewartlab/laws/law_registry.hpp"

namespace stewartlab {

TsmGains read_tsm_gains(TomlReader& t);
RobustTermParams read_robust_term(TomlReader& t);

// Their entries for `stewartlab laws`.
std::vector<LawParameter> tsm_gains_parameters();
std::vector<LawParameter> robust_term_parameters();
// friction_hat, which every model-based law has.
LawParameter friction_hat_parameter();

// `model`, which every model-based law has: "plate" (the paper's M0, C0, G0, the default) or
// "full" (the whole platform's M, C, G, legs included: full_terms).
ControlModel read_control_model(TomlReader& t);
LawParameter control_model_parameter();

}  // namespace stewartlab
