#pragma once
// The base universal joints of the U-P-S legs. Each joint's first axis is fixed in the base,
// rev1 = unit(n_home x z) with n_home the leg axis at the home pose (the MathWorks demo's axes);
// its second axis rides on the leg, perpendicular to rev1 and to the leg axis. Both plants use
// these axes, so that a leg's spin about its own axis is the same in both.
#include "stewartlab/error.hpp"
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

// rev1 for a leg whose axis at home is n_home. Throws InputError for a vertical leg (rev1 is
// then undefined).
inline Vec3 universal_first_axis(const Vec3& n_home) {
  const Vec3 c = n_home.cross(Vec3::UnitZ());
  if (c.norm() < 1e-9) {
    throw InputError(
        "a leg is vertical at the home pose: its universal joint's axes "
        "(unit(n x z)) are undefined");
  }
  return c.normalized();
}

// rev1 of every leg of the model.
inline LegPoints universal_first_axes(const PlatformModel& model) {
  LegKinematics home;
  leg_kinematics(model, model.home_pose, home);
  LegPoints axes;
  for (int i = 0; i < kLegCount; ++i) axes[i] = universal_first_axis(home.axis[i]);
  return axes;
}

}  // namespace stewartlab
