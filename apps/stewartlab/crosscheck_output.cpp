#include "crosscheck_output.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace stewartlab::cli {

namespace {

void print_pose(std::ostream& out, double position, double angle) {
  out << position << " m (X, Y, Z), " << angle << " rad (angles)";
}

}  // namespace

void CrosscheckTally::add(const Vec6& pose_error, const Vec6& force_error, double tolerance) {
  if (pose_error.array().isNaN().any()) return;
  ++checked;
  if (crosscheck_exceeds(pose_error, tolerance)) ++above;
  position = std::max(position, pose_error.head<3>().maxCoeff());
  angle = std::max(angle, pose_error.tail<3>().maxCoeff());
  force = std::max(force, force_error.maxCoeff());
}

void print_crosscheck(std::ostream& out, const CrosscheckTally& tally, double tolerance) {
  if (tally.checked == 0) return;
  out << std::setprecision(3) << "cross-check against Simbody: " << tally.checked
      << " run(s) checked, largest pose "
      << "discrepancy ";
  print_pose(out, tally.position, tally.angle);
  out << ", force " << tally.force << " N; " << tally.above << " above the tolerance " << tolerance
      << " m, rad\n";
}

void warn_crosscheck(std::ostream& err, const StudySpec& spec, const TrialOutcome& trial) {
  for (std::size_t c = 0; c < trial.runs.size(); ++c) {
    const CrosscheckError& r = trial.runs[c].crosscheck;
    if (!crosscheck_exceeds(r.pose, spec.crosscheck.tolerance)) continue;
    err << std::setprecision(3) << "warning: trial " << trial.id << ", " << spec.controllers[c].name
        << ": the task-space plant is further from Simbody than plant.crosscheck_tolerance ("
        << spec.crosscheck.tolerance << " m, rad): pose discrepancy ";
    print_pose(err, r.pose.head<3>().maxCoeff(), r.pose.tail<3>().maxCoeff());
    err << ", force " << r.force.maxCoeff() << " N\n";
  }
}

}  // namespace stewartlab::cli
