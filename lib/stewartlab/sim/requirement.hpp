#pragma once
// A requirement of a study ([requirements] of the study file, io/requirements_file.hpp): a
// bound on the magnitude of one signal of a run, over some of its channels, in one of two
// signal-temporal-logic forms. Its robustness margin (Donze and Maler's quantitative semantics)
// is how far the worst instant is from violating it, in the signal's units: positive when it
// holds with room to spare, zero on the boundary, negative when violated.
#include <string>
#include <vector>

#include "stewartlab/types.hpp"

namespace stewartlab {

// The signals a requirement may bound, as the run logs them (sim/signal_log.hpp).
enum class RequirementSignal {
  error,          // e = q - q^d, the true error per task axis (m, rad)
  force,          // the actuator forces the legs held (N)
  force_command,  // the controller's command per leg, before delay and limits (N)
};

enum class RequirementForm {
  // G_[from, to] (|x_i| <= bound_i) for every channel i:
  //   margin = min_i min_{from <= t <= to} (bound_i - |x_i(t)|).
  always,
  // F_[p, p + within] G_[., end] (|x_i| <= bound_i) for every channel i, p the end of the
  // run's force pulse ("back below the bound within `within` s of the pulse, and for good"):
  //   margin = min_i max_{p <= t' <= p + within} min_{t >= t'} (bound_i - |x_i(t)|).
  eventually_always,
};

struct RequirementSpec {
  std::string name;
  RequirementSignal signal = RequirementSignal::error;
  std::vector<int> channels;  // task axes (0 .. 5) or legs (0 .. 5)
  Vec6 bound = Vec6::Zero();  // per channel index, in the signal's units
  RequirementForm form = RequirementForm::always;
  double from = 0.0, to = 0.0;  // s: the interval of an `always` requirement
  double within = 0.0;          // s: of an `eventually_always` one
  std::string units;            // "m", "rad" or "N": the margin's
};

}  // namespace stewartlab
