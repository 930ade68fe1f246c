#include "stewartlab/parsers/study_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "stewartlab/config/key_override.hpp"
#include "stewartlab/config/toml_reader.hpp"
#include "stewartlab/config/toml_vec6.hpp"
#include "stewartlab/config/value_bounds.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "stewartlab/parsers/model_file.hpp"
#include "stewartlab/parsers/requirements_file.hpp"
#include "stewartlab/parsers/study_law_libraries.hpp"
#include "stewartlab/parsers/study_sweep.hpp"
#include "stewartlab/study/controller_names.hpp"
#include "stewartlab/study/sampled_loop.hpp"
#include "stewartlab/study/visited_inertia.hpp"

namespace stewartlab {
namespace {

std::vector<double> doubles(std::initializer_list<double> values) { return values; }

// "a, b, c": the allowed names of an error message.
template <std::size_t N>
std::string joined(const char* const (&names)[N]) {
  std::string text;
  for (const char* name : names) text += std::string(text.empty() ? "" : ", ") + name;
  return text;
}

// A distribution in its table form: { dist = "normal", mean = 1000, std = 100 } and so on.
Distribution read_distribution_table(TomlReader& d) {
  Distribution dist;
  const std::string kind = d.string("dist");
  if (kind == "fixed") {
    dist.value = d.number("value");
    return dist;
  }
  if (kind == "uniform" || kind == "log_uniform") {
    dist.kind = kind == "uniform" ? Distribution::Kind::uniform : Distribution::Kind::log_uniform;
    dist.low = d.number("low");
    dist.high = d.number("high");
    return dist;
  }
  if (kind == "normal" || kind == "truncated_normal") {
    dist.kind =
        kind == "normal" ? Distribution::Kind::normal : Distribution::Kind::truncated_normal;
    dist.mean = d.number("mean");
    dist.std = d.number("std");
    if (kind == "truncated_normal") {
      dist.low = d.number("low");
      dist.high = d.number("high");
    }
    return dist;
  }
  d.fail("dist",
         "unknown distribution \"" + kind + "\" (allowed: " + joined(kDistributionNames) + ")");
}

// An integer quantity (control_delay, in control periods): a number or [low, high] of whole
// numbers, the range drawing each of low .. high equally often (as uniform(low - 0.5, high + 0.5),
// rounded: the sampler rounds halves up); a table form's draws are rounded to the nearest whole
// number. Either way every draw must round into 0 .. kMaxControlDelay.
void read_whole_number_draws(TomlReader& u, const char* key, Distribution& d) {
  if (!u.is_table(key)) {
    const bool range = d.kind == Distribution::Kind::uniform;
    const double low = range ? d.low : d.value, high = range ? d.high : d.value;
    if (low != std::floor(low) || high != std::floor(high)) {
      std::ostringstream got;
      got << (range ? "[" : "") << low;
      if (range) got << ", " << high << "]";
      u.fail(key,
             "must be a whole number of control periods or [low, high] of whole numbers, got " +
                 got.str());
    }
    if (range) d = Distribution::uniform(low - 0.5, high + 0.5);
  }
  if (!(d.lower_bound() >= -0.5 && d.quantile(1.0) <= kMaxControlDelay + 0.5)) {
    u.fail(key, "draws must round to 0 .. " + std::to_string(kMaxControlDelay) +
                    " control periods, got " + d.text() +
                    " (a normal is unbounded: use truncated_normal with low >= -0.5)");
  }
}

// One quantity of [uncertainty]: a number (fixed), [low, high] (uniform) or a distribution
// table, which may also say `shared` for quantities with a value per leg or axis.
void read_quantity(TomlReader& u, Quantity q, double nominal, UncertainQuantity& out) {
  const QuantityInfo& info = kQuantities[static_cast<int>(q)];
  out.given = u.has(info.key);
  out.shared = info.components == Components::legs;
  if (!out.given && !info.always_recorded) return;
  if (u.is_table(info.key)) {
    TomlReader d = u.table(info.key);
    out.distribution = read_distribution_table(d);
    if (info.components != Components::one) out.shared = d.boolean_or("shared", out.shared);
    d.reject_unknown_keys();
  } else {
    // A number or [x, x] is fixed (recorded as such); [low, high] is uniform.
    const auto v = u.numbers_or_scalar(info.key, 2, doubles({nominal, nominal}));
    out.distribution =
        v[0] == v[1] ? Distribution::fixed_at(v[0]) : Distribution::uniform(v[0], v[1]);
  }
  try {
    out.distribution.validate(out.distribution.text());
  } catch (const InputError& err) {
    u.fail(info.key, err.what());
  }
  if (info.integer) read_whole_number_draws(u, info.key, out.distribution);
  if (info.non_negative && out.distribution.lower_bound() < 0.0) {
    u.fail(info.key, "must not go below 0, got " + out.distribution.text() +
                         " (a normal is unbounded: use truncated_normal with low >= 0, or "
                         "log_uniform)");
  }
  if (q == Quantity::leg_mass_scale && !out.shared && out.distribution.varies() &&
      !(out.distribution.lower_bound() > 0.0)) {
    u.fail(info.key, "drawn per leg must stay above 0 (every leg massive, or all massless)");
  }
}

// Refused at load, naming the key, rather than by the plant at trial 0 (plate_plant.cpp).
constexpr const char* kPlateTakesNoPayload =
    "the plate plant (plant.type = \"plate\") models the nominal plate alone: it takes no "
    "payload (use \"simbody\" or \"task_space\")";

void read_uncertainty(TomlReader u, StudySpec& spec) {
  UncertaintySpec& uncertainty = spec.uncertainty;
  const std::string sampling = u.string_or("sampling", "random");
  bool known = false;
  for (int k = 0; k < 3; ++k) {
    if (sampling == kSamplingDesignNames[k]) {
      uncertainty.sampling = static_cast<SamplingDesign>(k);
      known = true;
    }
  }
  if (!known) {
    u.fail("sampling",
           "must be \"random\", \"latin_hypercube\" or \"sobol\", got \"" + sampling + "\"");
  }
  const PlantConditions& c = spec.conditions;
  // The nominal values of the four quantities every study records (the others, when not set,
  // keep the plant's, sensor's and run's values and are not drawn).
  const double nominal[] = {c.friction.coulomb[0], c.payload.mass, 1.0, c.leg_mass_scale[0]};
  for (int q = 0; q < kQuantityCount; ++q) {
    read_quantity(u, static_cast<Quantity>(q), q < 4 ? nominal[q] : 0.0, uncertainty.quantities[q]);
  }
  // A payload the plate plant cannot carry is refused; a resolved study of the plate plant
  // records payload_mass fixed at 0, which must load again (the report's replays).
  const Distribution& payload = uncertainty[Quantity::payload_mass].distribution;
  if (spec.plant == PlantKind::plate && uncertainty[Quantity::payload_mass].given &&
      (payload.varies() || payload.quantile(0.5) != 0.0)) {
    u.fail("payload_mass", kPlateTakesNoPayload);
  }
  u.reject_unknown_keys();
}

// The fastest reference a loop sampled at f_c can follow: a fifth of the Nyquist rate, f_c / 10,
// so that every period of the reference spans at least ten control periods. Faster, the
// controller sees an aliased reference (at 1e200 rad/s its samples are noise) and a run records
// the divergence it causes, or a plant's failure, as a result.
constexpr double kControlPeriodsPerReferencePeriod = 10.0;

// duration * control_rate within this of a whole number is that number of control periods:
// products such as 0.3 s * 1000 Hz are not exact in binary.
constexpr double kPeriodRoundingTolerance = 1e-6;

std::string number_text(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

// A sinusoid's frequency on every axis is one the control rate resolves, and its velocity and
// acceleration amplitudes (amplitude * frequency, amplitude * frequency^2) are finite.
void check_sinusoid_resolved(TomlReader& t, const SinusoidTrajectory& s, double control_rate) {
  const double max_frequency = 2.0 * M_PI * control_rate / kControlPeriodsPerReferencePeriod;
  for (int i = 0; i < 6; ++i) {
    const double w = std::abs(s.frequency[i]);
    if (!(w <= max_frequency)) {
      t.fail("frequency", "axis " + std::to_string(i + 1) + ": " + number_text(s.frequency[i]) +
                              " rad/s is above what the control rate resolves: at most " +
                              number_text(max_frequency) + " rad/s (" +
                              number_text(max_frequency / (2.0 * M_PI)) +
                              " Hz, a fifth of the Nyquist rate of run.control_rate = " +
                              number_text(control_rate) + " Hz)");
    }
    const double a = std::abs(s.amplitude[i]);
    if (!std::isfinite(a * w) || !std::isfinite(a * w * w)) {
      t.fail("amplitude", "axis " + std::to_string(i + 1) + ": the reference's velocity or "
                          "acceleration (amplitude * frequency, amplitude * frequency^2) is not "
                          "a finite number");
    }
  }
}

// A point-to-point move lasts at least the period of the fastest sinusoid the control rate
// resolves, and its peak velocity (15/8 |goal - start| / T) and acceleration
// (10 / sqrt(3) |goal - start| / T^2) are finite.
void check_move_resolved(TomlReader& t, const PointToPointTrajectory& p, double control_rate) {
  const double shortest = kControlPeriodsPerReferencePeriod / control_rate;
  const double T = p.t1 - p.t0;
  if (!(T >= shortest)) {
    t.fail("t1", "the move (t1 - t0 = " + number_text(T) + " s) is shorter than the control rate "
                 "resolves: at least " + number_text(shortest) + " s (ten periods of "
                 "run.control_rate = " + number_text(control_rate) + " Hz)");
  }
  const double distance = (p.goal - p.start).cwiseAbs().maxCoeff();
  if (!std::isfinite(distance / T) || !std::isfinite(distance / (T * T))) {
    t.fail("goal", "the move's velocity or acceleration (|goal - start| / (t1 - t0), and over "
                   "its square) is not a finite number");
  }
}

// [trajectory] type when a file leaves it out.
constexpr const char* kDefaultTrajectoryType = "sinusoid";

std::shared_ptr<const Trajectory> read_trajectory(TomlReader t, const PlatformModel& model,
                                                  double control_rate) {
  const std::string type = t.string_or("type", kDefaultTrajectoryType);
  if (type == "sinusoid") {
    auto s = std::make_shared<SinusoidTrajectory>();
    s->offset = vec6_or_scalar(t, "offset", model.home_pose);
    s->amplitude = vec6_or_scalar(t, "amplitude", Vec6::Zero());
    s->frequency = vec6_or_scalar(t, "frequency", Vec6::Zero());
    s->phase = vec6_or_scalar(t, "phase", Vec6::Zero());
    check_sinusoid_resolved(t, *s, control_rate);
    t.reject_unknown_keys();
    return s;
  }
  if (type == "point_to_point") {
    auto p = std::make_shared<PointToPointTrajectory>();
    p->start = vec6_or_scalar(t, "start", model.home_pose);
    p->goal = vec6_or_scalar(t, "goal", model.home_pose);
    p->t0 = t.non_negative_or("t0", 0.0);
    p->t1 = t.number_or("t1", 1.0);
    if (!(p->t1 > p->t0)) t.fail("t1", "must be later than t0");
    check_move_resolved(t, *p, control_rate);
    t.reject_unknown_keys();
    return p;
  }
  t.fail("type", "must be \"sinusoid\" or \"point_to_point\", got \"" + type + "\"");
}

// The actuators between the controllers and the plant (plant/actuator_stage.hpp): read only when
// given, so that a study without them resolves to the configuration it had before they existed
// (and a file it started can be resumed).
void read_actuators(TomlReader& t, ActuatorSpec& actuators) {
  if (t.has("force_limit")) {
    const char* allowed = "one force L > 0 (N: the limits -L .. L) or [min, max] with min < max";
    std::ostringstream got;
    if (t.is_array("force_limit")) {
      const auto range = t.numbers("force_limit", 2);
      actuators.force_min = range[0];
      actuators.force_max = range[1];
      got << "[" << range[0] << ", " << range[1] << "]";
    } else {
      actuators.force_max = t.number("force_limit");
      actuators.force_min = -actuators.force_max;
      got << actuators.force_max;
    }
    if (!(actuators.force_min < actuators.force_max)) {
      t.fail("force_limit", std::string("must be ") + allowed + ", got " + got.str());
    }
    for (double f : {actuators.force_min, actuators.force_max}) {
      t.bounded("force_limit", f, kMaxForce, "N");
    }
  }
  if (t.has("control_delay")) {
    const std::int64_t delay = t.integer_or("control_delay", 0);
    if (delay < 0 || delay > kMaxControlDelay) {
      t.fail("control_delay", "must be a whole number of control periods, 0 .. " +
                                  std::to_string(kMaxControlDelay) + ", got " +
                                  std::to_string(delay));
    }
    actuators.delay = static_cast<int>(delay);
  }
}

void read_plant(TomlReader t, StudySpec& spec) {
  const std::string type = t.string_or("type", "simbody");
  if (type == "simbody") {
    spec.plant = PlantKind::simbody;
  } else if (type == "task_space") {
    spec.plant = PlantKind::task_space;
  } else if (type == "plate") {
    spec.plant = PlantKind::plate;
  } else {
    t.fail("type",
           "must be \"simbody\" (the closed chain), \"task_space\" (the same platform in "
           "task coordinates) or \"plate\" (the nominal plate alone), got \"" +
               type + "\"");
  }
  IntegratorSpec& integ = spec.integrator;
  const std::string name = t.string_or("integrator", integrator_kind_name(integ.kind));
  try {
    integ.kind = parse_integrator_kind(name);
  } catch (const InputError& err) {
    t.fail("integrator", err.what());
  }
  integ.fixed_step = t.non_negative_or("fixed_step", integ.fixed_step);
  integ.accuracy = t.positive_or("accuracy", integ.accuracy);
  integ.constraint_tolerance = t.positive_or("constraint_tolerance", integ.constraint_tolerance);
  // Read whatever the type: --plant may turn a Simbody study into a task-space one, which then
  // checks itself; on the other plants they do nothing.
  spec.crosscheck.every = t.integer_or("crosscheck_every", spec.crosscheck.every);
  if (spec.crosscheck.every < 0) t.fail("crosscheck_every", "must be >= 0 (0: no check)");
  spec.crosscheck.tolerance = t.positive_or("crosscheck_tolerance", spec.crosscheck.tolerance);

  PlantConditions& c = spec.conditions;
  c.friction.coulomb.setConstant(
      t.bounded("friction", t.non_negative_or("friction", 0.0), kMaxForce, "N"));
  c.friction.smoothing_velocity = t.non_negative_or("friction_smoothing_velocity", 0.01);
  c.friction.viscous = vec6_or_scalar(t, "viscous_friction", Vec6::Zero());
  if (!(c.friction.viscous.minCoeff() >= 0.0)) t.fail("viscous_friction", "must be >= 0");
  c.leg_mass_scale.setConstant(t.non_negative_or("leg_mass_scale", 1.0));
  read_actuators(t, spec.run.actuators);
  // No command would ever reach the actuators: the run would end `ok` on the plant's own motion.
  const double delay_time = spec.run.actuators.delay / spec.run.control_rate;
  if (spec.run.actuators.delay > 0 && delay_time >= spec.run.duration) {
    std::ostringstream why;
    why << "must be shorter than the run: " << spec.run.actuators.delay << " control periods are "
        << delay_time << " s, run.duration is " << spec.run.duration
        << " s (no command would reach the actuators)";
    t.fail("control_delay", why.str());
  }
  {
    TomlReader d = t.section("disturbance");
    c.disturbance.magnitude = vec6_or_scalar(d, "magnitude", Vec6::Zero());
    d.bounded("magnitude", c.disturbance.magnitude.cwiseAbs().maxCoeff(), kMaxForce, "N");
    c.disturbance.start = d.non_negative_or("start", 0.0);
    c.disturbance.end = d.non_negative_or("end", 0.0);
    if (c.disturbance.end < c.disturbance.start) d.fail("end", "must not be before start");
    d.reject_unknown_keys();
  }
  {
    TomlReader p = t.section("payload");
    c.payload.mass = p.bounded("mass", p.non_negative_or("mass", 0.0), kMaxMass, "kg");
    const auto offset = p.numbers_or_scalar("com_offset", 3, doubles({0.0, 0.0, 0.0}));
    for (double x : offset) p.bounded("com_offset", x, kMaxLength, "m");
    c.payload.com_offset = Vec3(offset[0], offset[1], offset[2]);
    const auto moments = p.numbers_or_scalar("inertia", 3, doubles({0.0, 0.0, 0.0}));
    for (double m : moments) {
      if (!(m >= 0.0)) p.fail("inertia", "principal moments must be >= 0");
      p.bounded("inertia", m, kMaxInertia, "kg m^2");
    }
    c.payload.inertia = Vec3(moments[0], moments[1], moments[2]).asDiagonal();
    if (spec.plant == PlantKind::plate && c.payload.mass != 0.0)
      p.fail("mass", kPlateTakesNoPayload);
    p.reject_unknown_keys();
  }
  t.reject_unknown_keys();
}

void read_run(TomlReader t, StudySpec& spec, const PlatformModel& model) {
  RunSpec& run = spec.run;
  run.duration = t.positive_or("duration", 5.0);
  run.control_rate = t.positive_or("control_rate", 1000.0);
  run.log_every = 0;  // the run's own bounds first, the log's once its rate is known
  if (auto violation = run_spec_violation(run)) t.fail(violation->key, violation->message);
  // A run simulates a whole number of control periods (control_steps rounds): another duration
  // would run longer or shorter than the file says, and its metrics would cover that span.
  const double periods = run.duration * run.control_rate;
  if (std::abs(periods - std::round(periods)) > kPeriodRoundingTolerance) {
    t.fail("duration", "must be a whole number of control periods (1 / run.control_rate = " +
                           number_text(1.0 / run.control_rate) + " s), got " +
                           number_text(run.duration) + " s = " + number_text(periods) +
                           " periods");
  }
  spec.log_rate = t.positive_or("log_rate", run.control_rate);
  const double ratio = run.control_rate / spec.log_rate;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0) {
    t.fail("log_rate", "must be at most control_rate and divide it (log every k-th control "
                       "period), got " + number_text(spec.log_rate) + " Hz with control_rate " +
                       number_text(run.control_rate) + " Hz");
  }
  run.log_every = static_cast<int>(std::min(std::round(ratio), kMaxControlSteps));
  RunSpec logged = run;  // a study that keeps no signals logs nothing
  if (spec.timeseries == 0) logged.log_every = 0;
  if (auto violation = run_spec_violation(logged)) t.fail(violation->key, violation->message);
  run.start_pose = vec6_or_scalar(t, "start_pose", model.home_pose);
  try {
    reachable_leg_kinematics(model, run.start_pose, "is not a pose the platform can take");
  } catch (const KinematicsError& err) {
    t.fail("start_pose", err.what());
  }
  run.start_rate = vec6_or_scalar(t, "start_rate", Vec6::Zero());
  run.metrics.duration = run.duration;
  run.metrics.settling_band = vec6_or_scalar(t, "settling_band", run.metrics.settling_band);
  if (!(run.metrics.settling_band.minCoeff() >= 0.0)) {
    t.fail("settling_band", "must be >= 0 (m for X, Y, Z; rad for angles)");
  }
  run.metrics.final_window = t.positive_or("final_window", std::min(1.0, run.duration));
  if (run.metrics.final_window > run.duration) {
    t.fail("final_window", "must not be longer than the run (duration)");
  }
  run.limits.max_constraint_error =
      t.positive_or("max_constraint_error", run.limits.max_constraint_error);
  run.limits.max_condition_number =
      t.positive_or("max_condition_number", run.limits.max_condition_number);
  t.reject_unknown_keys();
}

// At most this many poses of the reference are checked for reachability before a study runs:
// every control period of a run up to this long, evenly spaced ones beyond.
constexpr double kMaxReferenceChecks = 1e5;

// Throws InputError naming [trajectory] when the reference leaves the workspace during the run
// (sampled on the control grid), so that no trial starts a run that cannot be tracked.
void check_reference_reachable(TomlReader& root, const StudySpec& spec,
                               const PlatformModel& model) {
  const double steps = control_steps(spec.run);
  const double stride = std::max(1.0, std::ceil(steps / kMaxReferenceChecks));
  for (double k = 0.0; k <= steps; k += stride) {
    const double t = std::min(k, steps) / spec.run.control_rate;
    try {
      reachable_leg_kinematics(model, spec.trajectory->at(t).q, "");
    } catch (const KinematicsError& err) {
      std::ostringstream msg;
      msg << "the reference leaves the workspace at t = " << t << " s" << err.what();
      root.fail("trajectory", msg.str());
    }
  }
}

// Removes a child table's `replace` key and returns its value (false when absent).
bool take_replace(toml::table& child, const std::string& where) {
  const toml::node* replace = child.get("replace");
  if (!replace) return false;
  if (!replace->is_boolean()) throw InputError(where + "replace': must be true or false");
  const bool value = replace->value_or(false);
  child.erase("replace");
  return value;
}

// Merges `child` (from file `path`) into `base`. A child's table replaces the base's whole when
// it says `replace = true`; a [trajectory] also when its `type` differs from the base's (its keys
// depend on the type: a point_to_point reference has no amplitude; [plant]'s keys mean the same
// for both plants, so a plate variant keeps the base's friction); and [controllers] always, so
// that a variant names exactly its own laws. Otherwise tables merge key by key; anything else
// replaces.
void merge_into(toml::table& base, toml::table& child, const std::string& path,
                const std::string& prefix) {
  for (auto&& [key, node] : child) {
    const std::string name = prefix + std::string(key.str());
    toml::table* table = node.as_table();
    toml::table* existing = base[key.str()].as_table();
    const bool replace = table && take_replace(*table, path + ": key '" + name + ".");
    if (existing && table && !replace && name != "controllers") {
      // A base that leaves `type` out has the default type; a child that leaves it out keeps
      // the base's.
      const auto base_type = (*existing)["type"].value_or(std::string(kDefaultTrajectoryType));
      const auto child_type = (*table)["type"].value<std::string>();
      if (name != "trajectory" || !child_type || base_type == *child_type) {
        merge_into(*existing, *table, path, name + ".");
        continue;
      }
    }
    base.insert_or_assign(key, node);
  }
}

// The absolute form of `path`: the resolved configuration names the model file this way, so
// that a results file resumed from another working directory has the same configuration.
std::string absolute_path(const std::filesystem::path& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

// Parses a study file, following `extends = "other.toml"` (relative to the file). `model` is
// made absolute here, while the file it was written in is known.
toml::table parse_study_table(const std::string& path, int depth) {
  if (depth > 8) throw InputError(path + ": 'extends' chain longer than 8 files (a cycle?)");
  toml::table table = TomlReader::parse_file(path);
  const auto dir = std::filesystem::path(path).parent_path();
  if (auto model = table["model"].value<std::string>()) {
    table.insert_or_assign("model", absolute_path(dir / *model));
  }
  for (const char* key : {kPluginsKey, kPythonLawsKey}) {
    if (toml::array* files = table[key].as_array()) {
      for (toml::node& file : *files) {
        if (auto* name = file.as_string()) name->get() = absolute_path(dir / name->get());
      }
    }
  }
  const toml::node* extends = table.get("extends");
  if (!extends) return table;
  const auto base_name = extends->value<std::string>();
  if (!base_name) {
    throw InputError(path + ": key 'extends': must be the name of another study file");
  }
  toml::table merged = parse_study_table((dir / *base_name).lexically_normal().string(), depth + 1);
  table.erase("extends");
  merge_into(merged, table, path, "");
  return merged;
}

// One pass of the reader over the study's table, overrides applied (a StudyTableReader).
LoadedStudy read_study_table(const toml::table& table, const std::string& path,
                             const std::string& model_override,
                             const std::vector<std::string>& controller_names,
                             toml::table& config);

}  // namespace

namespace {

// Each controller's name becomes its results group: names that cannot name one, or one name
// twice (a hand-written controller named like a [sweep] variant), are refused at load, before
// any file is made.
void check_controller_names(const StudySpec& spec) {
  std::vector<std::string> names;
  for (const ControllerSpec& c : spec.controllers) {
    if (std::find(names.begin(), names.end(), c.name) != names.end()) {
      throw InputError(spec.source + ": controller '" + c.name +
                       "' is named twice: a [controllers] table named like a [sweep] variant "
                       "runs the same name twice; rename the table or drop that grid value");
    }
    names.push_back(c.name);
  }
  try {
    validate_controller_names(names);
  } catch (const InputError& err) {
    throw InputError(spec.source + ": " + err.what());
  }
}

}  // namespace

LoadedStudy load_study(const std::string& path, const StudyOverrides& overrides) {
  toml::table table = parse_study_table(path, 0);
  // Overrides go into the table itself, so that they are validated and recorded like the rest.
  for (const std::string& setting : overrides.settings) apply_setting(table, setting);
  if (overrides.trials) table.insert_or_assign("trials", *overrides.trials);
  if (overrides.seed) table.insert_or_assign("seed", *overrides.seed);
  if (overrides.timeseries) table.insert_or_assign("timeseries", *overrides.timeseries);
  if (!overrides.plant.empty()) {
    if (!table.contains("plant")) table.insert("plant", toml::table{});
    if (auto* plant = table["plant"].as_table()) plant->insert_or_assign("type", overrides.plant);
  }
  if (overrides.nominal) table.erase("uncertainty");  // every range falls back to its nominal
  if ((overrides.duration || overrides.control_rate) && !table.contains("run")) {
    table.insert("run", toml::table{});
  }
  if (auto* run = table["run"].as_table()) {
    if (overrides.duration) run->insert_or_assign("duration", *overrides.duration);
    if (overrides.control_rate) {
      run->insert_or_assign("control_rate", *overrides.control_rate);
      // A log rate the new control rate no longer divides is logged at the control rate.
      const auto log_rate = (*run)["log_rate"].value<double>();
      if (log_rate && *log_rate > *overrides.control_rate) run->erase("log_rate");
    }
  }
  if (!overrides.controllers.empty()) {
    const toml::table* all = table["controllers"].as_table();
    toml::table kept;
    for (const std::string& name : overrides.controllers) {
      if (kept.contains(name)) {
        throw InputError("--controllers names '" + name + "' twice: give each controller once");
      }
      if (!all || !all->contains(name)) {
        std::string known;
        if (all) {
          for (const std::string& key : TomlReader(*all, path).keys())
            known += (known.empty() ? "" : ", ") + key;
        }
        throw InputError(path + ": no controller '" + name +
                         "' in [controllers] (the study has: " + known + ")");
      }
      kept.insert(name, *all->get(name));
    }
    // The sweep of a controller left out goes with it.
    if (auto* sweep = table["sweep"].as_table()) {
      std::vector<std::string> dropped;
      for (const auto& [key, node] : *sweep) {
        const std::string c = swept_controller(std::string(key.str()), path + ": [sweep]");
        if (all->contains(c) && !kept.contains(c)) dropped.emplace_back(key.str());
      }
      for (const std::string& key : dropped) sweep->erase(key);
    }
    table.insert_or_assign("controllers", std::move(kept));
  }
  // Before the controllers are read: their laws may be the libraries' own.
  const std::vector<LawLibrary> libraries =
      load_study_law_libraries(table, path, overrides.plugins, overrides.python_laws);
  toml::table sweep;
  if (const toml::node* node = table.get("sweep")) {
    if (!node->is_table()) {
      throw InputError(path + ": key 'sweep': must be a table of grids (\"KEY\" = [v1, v2, ...])");
    }
    sweep = std::move(*table["sweep"].as_table());  // moved: its keys keep their file order
    table.erase("sweep");
  }
  const StudyTableReader read = [&](const toml::table& t, const std::vector<std::string>& names,
                                    toml::table& config) {
    return read_study_table(t, path, overrides.model, names, config);
  };
  toml::table config;
  LoadedStudy study = read(table, overrides.controllers, config);
  if (!sweep.empty()) apply_sweep(table, sweep, path, read, study, config);
  check_controller_names(study.spec);
  if (!libraries.empty()) config.insert("law_libraries", law_libraries_config(libraries));
  std::ostringstream text;
  text << config;
  study.spec.resolved_config = text.str();
  return study;
}

namespace {

LoadedStudy read_study_table(const toml::table& table, const std::string& path,
                             const std::string& model_override,
                             const std::vector<std::string>& controller_names,
                             toml::table& config) {
  toml::table resolved;
  TomlReader root(table, path, "", &resolved);
  StudySpec spec;
  spec.source = path;
  spec.name = root.string("name");
  spec.description = root.string_or("description", "");
  // The name is the results file's `study` attribute, a C string that a NUL would cut, and one
  // line of every summary.
  if (std::any_of(spec.name.begin(), spec.name.end(),
                  [](char ch) { return ch >= 0 && ch < 0x20; })) {
    root.fail("name", "must not hold control characters (a NUL, a line break, a tab)");
  }

  // The model (already absolute: parse_study_table).
  const std::string model_key = root.string("model");
  spec.model_path = model_override.empty() ? model_key : absolute_path(model_override);
  toml::table resolved_model;
  PlatformModel model = platform_model_from_toml(TomlReader::parse_file(spec.model_path),
                                                 spec.model_path, &resolved_model);

  // Loaded by load_study already; read here so that they are known keys, recorded.
  root.strings_if_given(kPluginsKey);
  root.strings_if_given(kPythonLawsKey);
  const std::int64_t seed = root.integer_or("seed", 1);
  if (seed < 0) root.fail("seed", "must be >= 0");
  spec.seed = static_cast<std::uint64_t>(seed);
  const std::int64_t trials = root.integer_or("trials", 1);
  if (trials < 1) root.fail("trials", "must be at least 1");
  spec.trials = trials;
  const std::int64_t timeseries = root.integer_or("timeseries", -1);
  if (timeseries < -1) root.fail("timeseries", "must be -1 (all trials), 0 or more");
  spec.timeseries = timeseries;

  read_run(root.section("run"), spec, model);
  read_plant(root.section("plant"), spec);
  {
    TomlReader s = root.section("sensor");
    spec.noise.power = vec6_or_scalar(s, "velocity_noise_power", Vec6::Zero());
    for (int i = 0; i < 6; ++i) {
      if (!(spec.noise.power[i] >= 0.0)) s.fail("velocity_noise_power", "must be >= 0");
    }
    spec.noise.sample_time = s.positive_or("velocity_noise_sample_time", 1e-3);
    spec.noise.rate_bias = vec6_or_scalar(s, "rate_bias", Vec6::Zero());
    spec.noise.pose_noise_std = vec6_or_scalar(s, "pose_noise_std", Vec6::Zero());
    if (!(spec.noise.pose_noise_std.minCoeff() >= 0.0)) s.fail("pose_noise_std", "must be >= 0");
    s.reject_unknown_keys();
  }
  spec.trajectory =
      read_trajectory(root.section("trajectory"), model, spec.run.control_rate);
  check_reference_reachable(root, spec, model);
  read_uncertainty(root.section("uncertainty"), spec);
  if (root.has("requirements")) {  // absent: nothing recorded, the resolved study as before
    const bool has_pulse = spec.conditions.disturbance.magnitude.any() ||
                           spec.uncertainty[Quantity::pulse_magnitude].given;
    spec.run.requirements = read_requirements(root.table("requirements"), spec.run, has_pulse);
  }
  {
    TomlReader controllers = root.table("controllers");
    // The file's order; --controller gives its own.
    const std::vector<std::string> names =
        controller_names.empty() ? controllers.keys() : controller_names;
    for (const std::string& name : names) {
      TomlReader c = controllers.table(name);
      const std::string law = c.string_or("law", name);
      const LawEntry* entry = nullptr;
      try {
        entry = &law_registry().find(law);
      } catch (const InputError& err) {
        c.fail("law", err.what());
      }
      auto setup = entry->read(c, model, path + ": [controllers." + name + "]");
      c.reject_unknown_keys();
      ControllerSpec controller;
      controller.name = name;
      controller.law = law;
      controller.setup = std::move(setup);
      spec.controllers.push_back(std::move(controller));
    }
    if (spec.controllers.empty()) controllers.fail("controllers", "names no controller");
  }
  root.reject_unknown_keys();
  {
    // M0's m_low over the visited poses: the plant's own is at least as large (legs add
    // inertia), so a configuration flagged here is beyond the limit on either plant.
    const double m_low = nominal_inertia_bounds(model, visited_poses(spec)).m_low;
    const double period = 1.0 / spec.run.control_rate;
    for (const ControllerSpec& c : spec.controllers) {
      const std::string warning = sampled_loop_warning(c, m_low, period);
      if (warning.empty()) continue;
      spec.warnings.push_back(warning);
      if (auto* table = resolved["controllers"][c.name].as_table()) {
        table->insert_or_assign("warnings", toml::array{warning});
      }
    }
  }

  resolved.insert_or_assign("model", spec.model_path);
  config = toml::table{};
  config.insert("study", std::move(resolved));
  config.insert("platform_model", std::move(resolved_model));
  return {std::move(model), std::move(spec)};
}

}  // namespace

}  // namespace stewartlab
