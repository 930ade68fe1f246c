#pragma once
// PlatformModel: the immutable description of a Stewart platform (geometry, masses, limits).
// Built once from a model file (parsers/model_file.hpp) and shared read-only by every algorithm and
// thread; everything that changes during a run lives elsewhere.
#include <string>

#include "stewartlab/types.hpp"

namespace stewartlab {

// Mass properties of a rigid body about its own mass centre, in its own axes.
struct RigidBody {
  double mass = 0.0;            // kg
  Mat3 inertia = Mat3::Zero();  // kg m^2, about the mass centre
};

// One part of a leg: a slender body whose axis is the leg axis. Its inertia is given
// about its mass centre, transverse (perpendicular to the leg axis) and axial.
struct LegPart {
  double mass = 0.0;                // kg
  double inertia_transverse = 0.0;  // kg m^2
  double inertia_axial = 0.0;       // kg m^2
  double length = 0.0;              // m, extent along the leg axis
  // m, along the leg axis: from the base joint for the lower part, from the top joint for the
  // upper part (each part rides with its own joint).
  double com_from_joint = 0.0;
};

struct PlatformModel {
  std::string name;
  std::string source;             // the file it was loaded from, for messages
  Vec3 gravity{0.0, 0.0, -9.81};  // m/s^2, base frame

  LegPoints base_points;          // m, b_i in the base frame
  LegPoints top_points;           // m, a_i in the plate frame (origin at the plate's mass centre)
  Vec6 home_pose = Vec6::Zero();  // task pose q at home

  RigidBody plate;    // the top plate: the nominal model's only body
  LegPart lower_leg;  // on the universal joint at the base
  LegPart upper_leg;  // on the prismatic joint, jointed to the plate at its top

  double stroke_min = 0.0;  // m, shortest allowed leg length (joint centre to joint centre)
  double stroke_max = 0.0;  // m, longest allowed leg length
};

}  // namespace stewartlab
