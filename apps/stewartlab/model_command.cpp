// `stewartlab model`: inverse kinematics and the nominal terms at one state.
#include <iomanip>
#include <iostream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "stewartlab/parsers/model_file.hpp"
#include "stewartlab/nominal/nominal_terms.hpp"
#include "stewartlab/plant/simbody_plant.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {
namespace {

struct ModelReport {
  PlatformModel model;
  Vec6 q, q_dot;
  LegKinematics kin;
  NominalTerms terms;
  Vec6 leg_rates;
  double condition;
  bool statics;        // whether the full plant's statics were asked for
  Vec6 static_forces;  // N, holding the full plant at rest (legs included)
  Mat6 task_inertia;   // the closed chain's inertia in task coordinates
};

nlohmann::json report_json(const ModelReport& r) {
  nlohmann::json out;
  out["model"] = r.model.name;
  out["pose"] = vector_json(r.q);
  out["rate"] = vector_json(r.q_dot);
  out["platform"] = {{"mass", r.model.plate.mass},
                     {"inertia", vector_json(Vec3(r.model.plate.inertia.diagonal()))}};
  out["base_points"] = points_json(r.model.base_points);
  out["top_points"] = points_json(r.model.top_points);
  out["rotation"] = matrix_json(r.kin.R);
  out["leg_lengths"] = vector_json(r.kin.length);
  out["leg_rates"] = vector_json(r.leg_rates);
  out["stroke"] = {r.model.stroke_min, r.model.stroke_max};
  out["condition_number"] = r.condition;
  out["J"] = matrix_json(r.terms.J);
  out["M0"] = matrix_json(r.terms.M0);
  out["C0"] = matrix_json(r.terms.C0);
  out["G0"] = vector_json(r.terms.G0);
  out["task_inertia"] = matrix_json(r.task_inertia);
  if (r.statics) out["static_forces"] = vector_json(r.static_forces);
  out["units"] = {{"pose", "m (X,Y,Z), rad (alpha,beta,gamma: R = Rx Ry Rz)"},
                  {"rate", "m/s, rad/s (Euler-angle rates)"},
                  {"leg_lengths", "m"},
                  {"leg_rates", "m/s"},
                  {"M0", "kg, kg m^2 blocks"},
                  {"G0", "N, N m"},
                  {"task_inertia", "kg, kg m^2 blocks (plate and legs, Simbody closed chain)"},
                  {"static_forces", "N per leg, positive extends"}};
  return out;
}

void print_matrix(std::ostream& out, const char* title, const Eigen::MatrixXd& m) {
  out << title << "\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out << "  ";
    for (Eigen::Index j = 0; j < m.cols(); ++j) out << " " << std::setw(12) << m(i, j);
    out << "\n";
  }
}

void print_table(std::ostream& out, const ModelReport& r) {
  out << std::setprecision(6);
  out << "model " << r.model.name << " (" << r.model.source << ")\n";
  out << "pose  [X Y Z m, alpha beta gamma rad]: " << r.q.transpose() << "\n";
  out << "rate  [m/s, rad/s]:                    " << r.q_dot.transpose() << "\n\n";
  out << "leg   length m   rate m/s   (stroke " << r.model.stroke_min << " .. "
      << r.model.stroke_max << " m)\n";
  for (int i = 0; i < kLegCount; ++i) {
    out << std::setw(3) << i + 1 << " " << std::setw(10) << r.kin.length[i] << " " << std::setw(10)
        << r.leg_rates[i] << "\n";
  }
  out << "\ncondition number of J: " << r.condition << "\n\n";
  print_matrix(out, "J (l_dot = J q_dot):", r.terms.J);
  print_matrix(out, "M0 (kg, kg m^2):", r.terms.M0);
  print_matrix(out, "C0:", r.terms.C0);
  print_matrix(out, "G0 (N, N m):", r.terms.G0.transpose());
  print_matrix(out,
               "task inertia of the closed chain, legs included (kg, kg m^2):", r.task_inertia);
  if (r.statics) {
    out << "\nstatic forces holding the full plant at rest (N, legs 1..6):\n  "
        << r.static_forces.transpose() << "\n";
  }
}

}  // namespace

int model_command(const std::vector<std::string>& args) {
  return run_guarded("model", [&] {
    po::options_description options("options");
    // One option per line, as Boost.Program_options reads best.
    // clang-format off
    options.add_options()
        ("model", po::value<std::string>()->default_value(STEWARTLAB_DEFAULT_MODEL),
         "platform model file (TOML)")
        ("pose", po::value<std::string>()->required(),
         "task pose x,y,z,alpha,beta,gamma (m, rad; plate mass centre, X-Y-Z Euler angles)")
        ("rate", po::value<std::string>()->default_value("0,0,0,0,0,0"),
         "task rates (m/s, rad/s; Euler-angle rates)")
        ("statics", "also the actuator forces holding the full plant (legs included) at rest "
                    "at the pose under gravity")
        ("json", "print one JSON object instead of the table");
    // clang-format on
    po::variables_map vm;
    if (parse_options("model --pose x,y,z,alpha,beta,gamma [options]",
                      "Inverse kinematics and the nominal task-space terms (the top plate alone)"
                      " at one state.",
                      options, args, vm)) {
      return kExitOk;
    }
    ModelReport r{load_platform_model(vm["model"].as<std::string>()),
                  parse_vec6("pose", vm["pose"].as<std::string>()),
                  parse_vec6("rate", vm["rate"].as<std::string>()),
                  {},
                  {},
                  {},
                  0.0,
                  vm.count("statics") > 0,
                  Vec6::Zero(),
                  Mat6::Zero()};
    nominal_terms(r.model, r.q, r.q_dot, r.terms, r.kin);
    if (auto violation = workspace_violation(r.model, r.kin)) {
      throw KinematicsError("--pose: " + *violation);
    }
    r.leg_rates = r.terms.J * r.q_dot;
    r.condition = condition_number(r.terms.J);
    const SimbodyPlant plant(r.model, PlantConditions{});
    r.task_inertia = plant.task_inertia(r.q);
    if (r.statics) r.static_forces = plant.static_forces(r.q);
    // The model's values are bounded (model_file), a rate is not: its products may overflow.
    const bool finite = r.terms.J.allFinite() && r.terms.M0.allFinite() && r.terms.C0.allFinite() &&
                        r.terms.G0.allFinite() && r.leg_rates.allFinite() &&
                        r.task_inertia.allFinite() && r.static_forces.allFinite();
    if (!finite) {
      throw InputError(
          "--rate: the terms at this state overflow (are not finite numbers); give "
          "smaller rates");
    }
    if (vm.count("json")) {
      std::cout << report_json(r).dump(2) << "\n";
    } else {
      print_table(std::cout, r);
    }
    return kExitOk;
  });
}

}  // namespace stewartlab::cli
