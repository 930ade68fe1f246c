#include "stewartlab/parsers/requirements_file.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace stewartlab {
namespace {

const char* const kAxisNames[6] = {"X", "Y", "Z", "alpha", "beta", "gamma"};

struct SignalName {
  const char* name;
  RequirementSignal signal;
};
const SignalName kSignals[] = {{"e", RequirementSignal::error},
                               {"force", RequirementSignal::force},
                               {"force_command", RequirementSignal::force_command}};

// The form keys: at most one of them is given (none: `always` over the whole run).
const char* const kFormKeys[] = {"during", "settled_by", "within_after_pulse"};

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The task axes a requirement on e names, all of one unit (so that its margin has one).
std::vector<int> read_axes(TomlReader& r, std::string& units) {
  const std::vector<std::string> names = r.strings_or("axes", {"X", "Y", "Z"});
  std::vector<int> axes;
  for (const std::string& name : names) {
    const auto* found = std::find(std::begin(kAxisNames), std::end(kAxisNames), name);
    if (found == std::end(kAxisNames)) {
      r.fail("axes", "unknown axis \"" + name + "\" (allowed: X, Y, Z, alpha, beta, gamma)");
    }
    const int axis = static_cast<int>(found - std::begin(kAxisNames));
    if (std::find(axes.begin(), axes.end(), axis) != axes.end()) {
      r.fail("axes", "names " + name + " twice");
    }
    axes.push_back(axis);
  }
  const bool linear = axes.front() < 3;
  for (int axis : axes) {
    if ((axis < 3) != linear) {
      r.fail("axes",
             "mixes X, Y, Z (m) with alpha, beta, gamma (rad): a margin has one unit; "
             "write two requirements");
    }
  }
  units = linear ? "m" : "rad";
  return axes;
}

// Whether [from, to] holds a control instant k / rate.
bool holds_control_instant(double from, double to, double rate) {
  return std::ceil(from * rate - 1e-9) <= std::floor(to * rate + 1e-9);
}

RequirementSpec read_requirement(TomlReader r, const std::string& name, const RunSpec& run,
                                 bool has_pulse) {
  RequirementSpec spec;
  spec.name = name;
  const std::string signal = r.string("signal");
  const auto* found = std::find_if(std::begin(kSignals), std::end(kSignals),
                                   [&](const SignalName& s) { return signal == s.name; });
  if (found == std::end(kSignals)) {
    r.fail("signal", "unknown signal \"" + signal + "\" (allowed: e, force, force_command)");
  }
  spec.signal = found->signal;
  const bool on_error = spec.signal == RequirementSignal::error;
  if (on_error) {
    spec.channels = read_axes(r, spec.units);
  } else {
    spec.channels = {0, 1, 2, 3, 4, 5};  // every leg
    spec.units = "N";
  }

  const char* form_key = nullptr;
  for (const char* key : kFormKeys) {
    if (!r.has(key)) continue;
    if (form_key) r.fail(key, std::string("cannot be given with ") + form_key + ": one form");
    form_key = key;
  }
  const std::string form = form_key ? form_key : "during";
  const double duration = run.duration;
  if (form == "settled_by" && !on_error) {
    r.fail("settled_by", "is for signal \"e\" (its band is run.settling_band, per axis)");
  }

  // The bound: `below`, or for settled_by the run's settling band of each axis by default.
  if (form == "settled_by" && !r.has("below")) {
    std::vector<double> band;
    for (int axis : spec.channels) {
      spec.bound[axis] = run.metrics.settling_band[axis];
      band.push_back(spec.bound[axis]);
    }
    r.numbers_or_scalar("below", band.size(), band);  // records the default
  } else {
    spec.bound.setConstant(r.positive("below"));
  }

  if (form == "during") {
    const std::vector<double> interval =
        r.has("during") ? r.numbers("during", 2) : r.numbers_or_scalar("during", 2, {0, duration});
    spec.from = interval[0];
    spec.to = interval[1];
    if (!(spec.from < spec.to)) {
      r.fail("during", "is an empty interval [" + text(spec.from) + ", " + text(spec.to) +
                           "]: low must be below high");
    }
    if (spec.from < 0.0 || spec.to > duration) {
      r.fail("during", "must lie in the run, [0, " + text(duration) + "] s, got [" +
                           text(spec.from) + ", " + text(spec.to) + "]");
    }
  } else if (form == "settled_by") {
    spec.from = r.non_negative("settled_by");
    spec.to = duration;
    if (!(spec.from < duration)) {
      r.fail("settled_by", "must be before the run's end (" + text(duration) + " s)");
    }
  } else {
    spec.form = RequirementForm::eventually_always;
    spec.within = r.positive("within_after_pulse");
    if (!has_pulse) {
      r.fail("within_after_pulse",
             "needs a force pulse (plant.disturbance, or "
             "uncertainty.pulse_magnitude), and the study has none");
    }
  }
  if (spec.form == RequirementForm::always &&
      !holds_control_instant(spec.from, spec.to, run.control_rate)) {
    r.fail(form_key ? form_key : "during",
           "holds no control instant (one every " + text(1.0 / run.control_rate) + " s)");
  }
  r.reject_unknown_keys();
  return spec;
}

}  // namespace

std::vector<RequirementSpec> read_requirements(TomlReader requirements, const RunSpec& run,
                                               bool has_pulse) {
  std::vector<RequirementSpec> specs;
  for (const std::string& name : requirements.keys()) {
    if (name.empty() || std::any_of(name.begin(), name.end(), [](char ch) {
          return (ch >= 0 && ch < 0x20) || ch == '/' || ch == ',';
        })) {
      requirements.fail(name,
                        "a requirement's name is a results column: not empty, no control "
                        "characters, '/' or ','");
    }
    specs.push_back(read_requirement(requirements.table(name), name, run, has_pulse));
  }
  requirements.reject_unknown_keys();
  return specs;
}

}  // namespace stewartlab
