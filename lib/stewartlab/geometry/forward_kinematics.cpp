#include "stewartlab/geometry/forward_kinematics.hpp"

#include <Eigen/LU>
#include <sstream>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/geometry/workspace.hpp"

namespace stewartlab {

ForwardKinematicsResult forward_kinematics(const PlatformModel& model, const Vec6& lengths,
                                           const Vec6& guess,
                                           const ForwardKinematicsOptions& options) {
  if (auto violation = stroke_violation(model, lengths)) {
    throw KinematicsError("forward kinematics: " + *violation);
  }
  LegKinematics kin;
  Vec6 q = guess;
  leg_kinematics(model, q, kin);
  double residual = (kin.length - lengths).cwiseAbs().maxCoeff();
  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    if (residual <= options.tolerance) return {q, iteration, residual};
    if (iteration == options.max_iterations) break;
    const Eigen::PartialPivLU<Mat6> lu(kin.J);
    if (!(std::abs(lu.determinant()) > 1e-14)) {
      throw KinematicsError("forward kinematics: J became singular during the iteration");
    }
    const Vec6 step = lu.solve(kin.length - lengths);
    // Newton step, halved while it does not reduce the residual (keeps far guesses stable).
    double scale = 1.0;
    Vec6 trial;
    double trial_residual = residual;
    for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
      trial = q - scale * step;
      leg_kinematics(model, trial, kin);
      trial_residual = (kin.length - lengths).cwiseAbs().maxCoeff();
      if (trial_residual < residual) break;
    }
    q = trial;
    residual = trial_residual;
  }
  std::ostringstream msg;
  msg << "forward kinematics did not converge in " << options.max_iterations
      << " iterations (residual " << residual << " m, tolerance " << options.tolerance
      << " m): the lengths may describe a pose outside the workspace or far from the guess";
  throw KinematicsError(msg.str());
}

}  // namespace stewartlab
