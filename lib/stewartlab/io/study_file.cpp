#include "stewartlab/io/study_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "stewartlab/io/model_file.hpp"
#include "stewartlab/io/toml_reader.hpp"
#include "stewartlab/io/value_bounds.hpp"

namespace stewartlab {
namespace {

Vec6 vec6(const std::vector<double>& v) { return Eigen::Map<const Vec6>(v.data()); }
std::vector<double> list(const Vec6& v) { return {v.data(), v.data() + 6}; }

Vec6 vec6_or_scalar(TomlReader& t, std::string_view key, const Vec6& fallback) {
  return vec6(t.numbers_or_scalar(key, 6, list(fallback)));
}

std::vector<double> doubles(std::initializer_list<double> values) { return values; }

RobustTermParams read_robust(TomlReader& t) {
  RobustTermParams p;
  const auto rho = t.numbers_or_scalar("rho", 3, doubles({p.rho.rho0, p.rho.rho1, p.rho.rho2}));
  p.rho = {rho[0], rho[1], rho[2]};
  p.k = t.number_or("k", p.k);
  p.epsilon = t.number_or("epsilon", p.epsilon);
  const std::string switching = t.string_or("switching", "continuous");
  if (switching == "continuous") {
    p.switching = RobustSwitch::continuous;
  } else if (switching == "literal") {
    p.switching = RobustSwitch::literal;
  } else {
    t.fail("switching",
           "must be \"continuous\" (rho ||s|| >= epsilon) or \"literal\" "
           "(||s|| >= epsilon), got \"" +
               switching + "\"");
  }
  return p;
}

TsmGains read_tsm(TomlReader& t) {
  TsmGains g;
  g.Lambda = vec6_or_scalar(t, "lambda", g.Lambda);
  g.alpha = t.number_or("alpha", g.alpha);
  g.beta = t.number_or("beta", g.beta);
  g.xi = t.number_or("xi", g.xi);
  g.K1 = vec6_or_scalar(t, "k1", g.K1);
  g.K2 = vec6_or_scalar(t, "k2", g.K2);
  return g;
}

LawParams read_law(TomlReader& t, const std::string& law, const PlatformModel& model) {
  if (law == "tsmc_prototype") {
    TsmcPrototypeParams p;
    p.tsm = read_tsm(t);
    p.robust = read_robust(t);
    p.friction_hat = vec6_or_scalar(t, "friction_hat", p.friction_hat);
    return p;
  }
  if (law == "robust_nonlinear") {
    RobustNonlinearParams p;
    p.Lambda = vec6_or_scalar(t, "lambda", p.Lambda);
    p.K = vec6_or_scalar(t, "k_gain", p.K);
    p.robust = read_robust(t);
    p.friction_hat = vec6_or_scalar(t, "friction_hat", p.friction_hat);
    return p;
  }
  if (law == "ctsmc") {
    CtsmcParams p;
    p.tsm = read_tsm(t);
    p.friction_hat = vec6_or_scalar(t, "friction_hat", p.friction_hat);
    return p;
  }
  if (law == "leg_pid") {
    LegPidParams p;
    p.kp = t.number_or("kp", p.kp);
    p.ki = t.number_or("ki", p.ki);
    p.kd = t.number_or("kd", p.kd);
    p.preload = t.number_or("preload", LegPidParams::demo_preload(model));
    return p;
  }
  if (law == "computed_torque") {
    ComputedTorqueParams p;
    p.kp = vec6_or_scalar(t, "kp", p.kp);
    p.kd = vec6_or_scalar(t, "kd", p.kd);
    p.friction_hat = vec6_or_scalar(t, "friction_hat", p.friction_hat);
    return p;
  }
  std::string allowed;
  for (const char* name : kLawNames) allowed += std::string(allowed.empty() ? "" : ", ") + name;
  t.fail("law", "unknown control law \"" + law + "\" (allowed: " + allowed + ")");
}

void validate_law(const LawParams& params, const std::string& where) {
  std::visit([&](const auto& p) { p.validate(where); }, params);
}

Range read_range(TomlReader& t, std::string_view key, double nominal) {
  const auto v = t.numbers_or_scalar(key, 2, doubles({nominal, nominal}));
  if (!(v[0] <= v[1])) t.fail(key, "must be [low, high] with low <= high");
  return {v[0], v[1]};
}

std::shared_ptr<const Trajectory> read_trajectory(TomlReader t, const PlatformModel& model) {
  const std::string type = t.string_or("type", "sinusoid");
  if (type == "sinusoid") {
    auto s = std::make_shared<SinusoidTrajectory>();
    s->offset = vec6_or_scalar(t, "offset", model.home_pose);
    s->amplitude = vec6_or_scalar(t, "amplitude", Vec6::Zero());
    s->frequency = vec6_or_scalar(t, "frequency", Vec6::Zero());
    s->phase = vec6_or_scalar(t, "phase", Vec6::Zero());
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
    t.reject_unknown_keys();
    return p;
  }
  t.fail("type", "must be \"sinusoid\" or \"point_to_point\", got \"" + type + "\"");
}

void read_plant(TomlReader t, StudySpec& spec) {
  const std::string type = t.string_or("type", "simbody");
  if (type == "simbody") {
    spec.plant = PlantKind::simbody;
  } else if (type == "plate") {
    spec.plant = PlantKind::plate;
  } else {
    t.fail("type",
           "must be \"simbody\" (the closed chain) or \"plate\" (the nominal plate "
           "alone), got \"" +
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

  PlantConditions& c = spec.conditions;
  c.friction.coulomb.setConstant(
      t.bounded("friction", t.non_negative_or("friction", 0.0), kMaxForce, "N"));
  c.friction.smoothing_velocity = t.non_negative_or("friction_smoothing_velocity", 0.01);
  c.leg_mass_scale = t.non_negative_or("leg_mass_scale", 1.0);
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
    p.reject_unknown_keys();
  }
  t.reject_unknown_keys();
}

void read_run(TomlReader t, StudySpec& spec, const PlatformModel& model) {
  TrialSpec& trial = spec.trial;
  trial.duration = t.positive_or("duration", 5.0);
  trial.control_rate = t.positive_or("control_rate", 1000.0);
  trial.log_every = 0;  // the run's own bounds first, the log's once its rate is known
  if (auto violation = trial_spec_violation(trial)) t.fail(violation->key, violation->message);
  spec.log_rate = t.positive_or("log_rate", trial.control_rate);
  const double ratio = trial.control_rate / spec.log_rate;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0) {
    t.fail("log_rate", "must divide control_rate (log every k-th control period)");
  }
  trial.log_every = static_cast<int>(std::min(std::round(ratio), kMaxControlSteps));
  TrialSpec logged = trial;  // a study that keeps no signals logs nothing
  if (spec.timeseries == 0) logged.log_every = 0;
  if (auto violation = trial_spec_violation(logged)) t.fail(violation->key, violation->message);
  trial.start_pose = vec6_or_scalar(t, "start_pose", model.home_pose);
  try {
    reachable_leg_kinematics(model, trial.start_pose, "is not a pose the platform can take");
  } catch (const KinematicsError& err) {
    t.fail("start_pose", err.what());
  }
  trial.start_rate = vec6_or_scalar(t, "start_rate", Vec6::Zero());
  trial.metrics.duration = trial.duration;
  trial.metrics.settling_band = vec6_or_scalar(t, "settling_band", trial.metrics.settling_band);
  if (!(trial.metrics.settling_band.minCoeff() >= 0.0)) {
    t.fail("settling_band", "must be >= 0 (m for X, Y, Z; rad for angles)");
  }
  trial.metrics.final_window = t.positive_or("final_window", std::min(1.0, trial.duration));
  if (trial.metrics.final_window > trial.duration) {
    t.fail("final_window", "must not be longer than the run (duration)");
  }
  trial.limits.max_constraint_error =
      t.positive_or("max_constraint_error", trial.limits.max_constraint_error);
  trial.limits.max_condition_number =
      t.positive_or("max_condition_number", trial.limits.max_condition_number);
  t.reject_unknown_keys();
}

// At most this many poses of the reference are checked for reachability before a study runs:
// every control period of a run up to this long, evenly spaced ones beyond.
constexpr double kMaxReferenceChecks = 1e5;

// Throws InputError naming [trajectory] when the reference leaves the workspace during the run
// (sampled on the control grid), so that no trial starts a run that cannot be tracked.
void check_reference_reachable(TomlReader& root, const StudySpec& spec,
                               const PlatformModel& model) {
  const double steps = control_steps(spec.trial);
  const double stride = std::max(1.0, std::ceil(steps / kMaxReferenceChecks));
  for (double k = 0.0; k <= steps; k += stride) {
    const double t = std::min(k, steps) / spec.trial.control_rate;
    try {
      reachable_leg_kinematics(model, spec.trajectory->at(t).q, "");
    } catch (const KinematicsError& err) {
      std::ostringstream msg;
      msg << "the reference leaves the workspace at t = " << t << " s" << err.what();
      root.fail("trajectory", msg.str());
    }
  }
}

// Merges `child` into `base`: tables merge key by key, anything else (and the whole
// [controllers] table, so that a variant names exactly its own laws) replaces.
void merge_into(toml::table& base, const toml::table& child, bool top_level) {
  for (const auto& [key, node] : child) {
    toml::node* existing = base.get(key.str());
    const bool replace_whole = top_level && key.str() == "controllers";
    if (existing && existing->is_table() && node.is_table() && !replace_whole) {
      merge_into(*existing->as_table(), *node.as_table(), false);
    } else {
      base.insert_or_assign(key, node);
    }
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
  const toml::node* extends = table.get("extends");
  if (!extends) return table;
  const auto base_name = extends->value<std::string>();
  if (!base_name) {
    throw InputError(path + ": key 'extends': must be the name of another study file");
  }
  toml::table merged = parse_study_table((dir / *base_name).lexically_normal().string(), depth + 1);
  table.erase("extends");
  merge_into(merged, table, true);
  return merged;
}

}  // namespace

LoadedStudy load_study(const std::string& path, const StudyOverrides& overrides) {
  toml::table table = parse_study_table(path, 0);
  // Overrides go into the table itself, so that they are validated and recorded like the rest.
  if (overrides.trials) table.insert_or_assign("trials", *overrides.trials);
  if (overrides.seed) table.insert_or_assign("seed", *overrides.seed);
  if (overrides.timeseries) table.insert_or_assign("timeseries", *overrides.timeseries);
  if (overrides.duration) {
    if (!table.contains("run")) table.insert("run", toml::table{});
    if (auto* run = table["run"].as_table()) run->insert_or_assign("duration", *overrides.duration);
  }
  if (!overrides.controllers.empty()) {
    const toml::table* all = table["controllers"].as_table();
    toml::table kept;
    for (const std::string& name : overrides.controllers) {
      if (!all || !all->contains(name)) {
        std::string known;
        if (all) {
          for (const auto& [key, node] : *all)
            known += (known.empty() ? "" : ", ") + std::string(key.str());
        }
        throw InputError(path + ": no controller '" + name +
                         "' in [controllers] (the study has: " + known + ")");
      }
      kept.insert(name, *all->get(name));
    }
    table.insert_or_assign("controllers", std::move(kept));
  }
  toml::table resolved;
  TomlReader root(table, path, "", &resolved);
  StudySpec spec;
  spec.source = path;
  spec.name = root.string("name");
  spec.description = root.string_or("description", "");

  // The model (already absolute: parse_study_table).
  const std::string model_key = root.string("model");
  spec.model_path = overrides.model.empty() ? model_key : absolute_path(overrides.model);
  toml::table resolved_model;
  PlatformModel model = platform_model_from_toml(TomlReader::parse_file(spec.model_path),
                                                 spec.model_path, &resolved_model);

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
    s.reject_unknown_keys();
  }
  spec.trajectory = read_trajectory(root.section("trajectory"), model);
  check_reference_reachable(root, spec, model);
  {
    TomlReader u = root.section("uncertainty");
    const PlantConditions& c = spec.conditions;
    spec.uncertainty.friction_coeff = read_range(u, "friction_coeff", c.friction.coulomb[0]);
    u.bounded("friction_coeff", spec.uncertainty.friction_coeff.high, kMaxForce, "N");
    spec.uncertainty.payload_mass = read_range(u, "payload_mass", c.payload.mass);
    u.bounded("payload_mass", spec.uncertainty.payload_mass.high, kMaxMass, "kg");
    spec.uncertainty.noise_std_scale = read_range(u, "noise_std_scale", 1.0);
    spec.uncertainty.leg_mass_scale = read_range(u, "leg_mass_scale", c.leg_mass_scale);
    if (spec.uncertainty.friction_coeff.low < 0.0 || spec.uncertainty.payload_mass.low < 0.0 ||
        spec.uncertainty.noise_std_scale.low < 0.0 || spec.uncertainty.leg_mass_scale.low < 0.0) {
      throw InputError(path + ": [uncertainty]: ranges must not go below 0");
    }
    u.reject_unknown_keys();
  }
  {
    TomlReader controllers = root.table("controllers");
    // The file's tables come sorted by name; --controller gives its own order.
    const std::vector<std::string> names =
        overrides.controllers.empty() ? controllers.keys() : overrides.controllers;
    for (const std::string& name : names) {
      TomlReader c = controllers.table(name);
      const std::string law = c.string_or("law", name);
      ControllerSpec controller{name, read_law(c, law, model)};
      c.reject_unknown_keys();
      validate_law(controller.params, path + ": [controllers." + name + "]");
      spec.controllers.push_back(std::move(controller));
    }
    if (spec.controllers.empty()) controllers.fail("controllers", "names no controller");
  }
  root.reject_unknown_keys();

  resolved.insert_or_assign("model", spec.model_path);
  toml::table config;
  config.insert("study", std::move(resolved));
  config.insert("platform_model", std::move(resolved_model));
  std::ostringstream text;
  text << config;
  spec.resolved_config = text.str();
  return {std::move(model), std::move(spec)};
}

}  // namespace stewartlab
