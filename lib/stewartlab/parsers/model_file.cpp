#include "stewartlab/parsers/model_file.hpp"

#include <cmath>
#include <sstream>

#include "stewartlab/config/toml_reader.hpp"
#include "stewartlab/config/value_bounds.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/geometry/workspace.hpp"

namespace stewartlab {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinPointSeparation = 1e-6;  // m: closer attachment points are "coincident"

std::string str(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Attachment points: either `radius` with `angles_deg` (points on a circle at z = 0), or
// `points` as six [x, y, z].
LegPoints read_points(TomlReader& t) {
  LegPoints points;
  if (t.has("points")) {
    if (t.has("radius") || t.has("angles_deg")) {
      t.fail("points", "give either 'points' or 'radius' with 'angles_deg', not both");
    }
    const auto rows = t.number_rows("points", kLegCount, 3);
    for (int i = 0; i < kLegCount; ++i) {
      for (double x : rows[i]) t.bounded("points", x, kMaxLength, "m");
      points[i] = Vec3(rows[i][0], rows[i][1], rows[i][2]);
    }
  } else {
    const double radius = t.bounded("radius", t.positive("radius"), kMaxLength, "m");
    const auto angles = t.numbers("angles_deg", kLegCount);
    for (int i = 0; i < kLegCount; ++i) {
      // One turn either way: past it an angle means nothing more, and past about 1e16 degrees
      // the cosine of it is rounding noise.
      const double a = t.bounded("angles_deg", angles[i], kMaxAngleDeg, "degrees") * kPi / 180.0;
      points[i] = Vec3(radius * std::cos(a), radius * std::sin(a), 0.0);
    }
  }
  for (int i = 0; i < kLegCount; ++i) {
    for (int j = 0; j < i; ++j) {
      if ((points[i] - points[j]).norm() < kMinPointSeparation) {
        t.fail(t.has("points") ? "points" : "angles_deg",
               "points of legs " + std::to_string(j + 1) + " and " + std::to_string(i + 1) +
                   " coincide (closer than 1e-6 m)");
      }
    }
  }
  return points;
}

RigidBody read_plate(TomlReader t) {
  RigidBody plate;
  plate.mass = t.bounded("mass", t.positive("mass"), kMaxMass, "kg");
  const auto inertia = t.numbers("inertia", 3);
  for (double v : inertia) {
    if (!(v > 0.0)) t.fail("inertia", "principal moments must be positive, got " + str(v));
    t.bounded("inertia", v, kMaxInertia, "kg m^2");
  }
  // A real body's principal moments satisfy the triangle inequality (Ixx + Iyy >= Izz, ...).
  for (int i = 0; i < 3; ++i) {
    if (inertia[i] > inertia[(i + 1) % 3] + inertia[(i + 2) % 3]) {
      t.fail("inertia",
             "is not a physical inertia: each principal moment must be at most the "
             "sum of the other two");
    }
  }
  plate.inertia = Vec3(inertia[0], inertia[1], inertia[2]).asDiagonal();
  t.reject_unknown_keys();
  return plate;
}

LegPart read_leg_part(TomlReader t, std::string_view com_key) {
  LegPart part;
  part.mass = t.bounded("mass", t.non_negative("mass"), kMaxMass, "kg");
  part.inertia_transverse =
      t.bounded("inertia_transverse", t.non_negative("inertia_transverse"), kMaxInertia, "kg m^2");
  part.inertia_axial =
      t.bounded("inertia_axial", t.non_negative("inertia_axial"), kMaxInertia, "kg m^2");
  part.length = t.bounded("length", t.positive("length"), kMaxLength, "m");
  part.com_from_joint = t.non_negative(com_key);
  if (part.inertia_axial > 2.0 * part.inertia_transverse) {
    t.fail("inertia_axial",
           "is not a physical inertia: must be at most twice "
           "inertia_transverse");
  }
  if (part.mass > 0.0 && part.inertia_transverse <= 0.0) {
    t.fail("inertia_transverse", "must be positive for a part with mass");
  }
  if (part.com_from_joint > part.length) {
    t.fail(com_key, "must lie on the part: at most its length " + str(part.length) + " m");
  }
  t.reject_unknown_keys();
  return part;
}

}  // namespace

PlatformModel platform_model_from_toml(const toml::table& table, const std::string& source,
                                       toml::table* resolved) {
  TomlReader root(table, source, "", resolved);
  PlatformModel model;
  model.source = source;
  model.name = root.string("name");
  const auto g = root.numbers("gravity", 3);
  for (double x : g) root.bounded("gravity", x, kMaxGravity, "m/s^2");
  model.gravity = Vec3(g[0], g[1], g[2]);

  {
    TomlReader base = root.table("base");
    model.base_points = read_points(base);
    base.reject_unknown_keys();
  }
  {
    TomlReader top = root.table("top");
    model.top_points = read_points(top);
    model.home_pose[2] = top.bounded("home_height", top.positive("home_height"), kMaxLength, "m");
    top.reject_unknown_keys();
  }
  model.plate = read_plate(root.table("plate"));
  {
    TomlReader leg = root.table("leg");
    model.lower_leg = read_leg_part(leg.table("lower"), "com_from_base_joint");
    model.upper_leg = read_leg_part(leg.table("upper"), "com_from_top_joint");
    TomlReader stroke = leg.table("stroke");
    model.stroke_min = stroke.bounded("min_length", stroke.positive("min_length"), kMaxLength, "m");
    model.stroke_max = stroke.bounded("max_length", stroke.positive("max_length"), kMaxLength, "m");
    if (model.stroke_max <= model.stroke_min) {
      stroke.fail("max_length",
                  "must be greater than min_length (" + str(model.stroke_min) + " m)");
    }
    stroke.reject_unknown_keys();
    leg.reject_unknown_keys();
  }
  root.reject_unknown_keys();

  LegKinematics home;
  leg_kinematics(model, model.home_pose, home);
  if (auto violation = workspace_violation(model, home)) {
    throw InputError(source + ": the home pose (top.home_height) is not reachable: " + *violation);
  }
  return model;
}

PlatformModel load_platform_model(const std::string& path) {
  return platform_model_from_toml(TomlReader::parse_file(path), path);
}

}  // namespace stewartlab
