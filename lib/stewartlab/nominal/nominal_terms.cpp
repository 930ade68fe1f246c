#include "stewartlab/nominal/nominal_terms.hpp"

#include "stewartlab/geometry/rotation.hpp"

namespace stewartlab {

// Derivation. With p the plate's mass centre, theta the Euler angles and w = Q theta_dot the
// world angular velocity, the kinetic energy is T = 1/2 m |p_dot|^2 + 1/2 w^T Iw w with
// Iw = R Ib R^T. Newton-Euler in world axes, Iw w_dot + w x Iw w = tau, with
// w_dot = Q theta_ddot + Q_dot theta_dot, projected on the Euler rates by Q^T gives
//   M0_rot = Q^T Iw Q,   C0_rot = Q^T (Iw Q_dot + skew(w) Iw Q).
// M0_dot - 2 C0 = (Q_dot^T Iw Q - Q^T Iw Q_dot) - Q^T (skew(w) Iw + Iw skew(w)) Q: both terms
// are skew-symmetric, so Property 2 holds. The translational block is m I with no C0 term, and
// G0 = dV/dq with V = -m g . p.
void nominal_terms(const PlatformModel& model, const Vec6& q, const Vec6& q_dot, NominalTerms& out,
                   LegKinematics& kin) {
  leg_kinematics(model, q, kin);
  out.J = kin.J;

  const double mass = model.plate.mass;
  const Mat3 Q = euler_rate_map(q[3], q[4]);
  const Mat3 Q_dot = euler_rate_map_derivative(q[3], q[4], q_dot[3], q_dot[4]);
  const Mat3 Iw = kin.R * model.plate.inertia * kin.R.transpose();
  const Vec3 w = Q * q_dot.tail<3>();
  const Mat3 IwQ = Iw * Q;

  out.M0.setZero();
  out.M0.topLeftCorner<3, 3>().diagonal().setConstant(mass);
  out.M0.bottomRightCorner<3, 3>().noalias() = Q.transpose() * IwQ;

  out.C0.setZero();
  out.C0.bottomRightCorner<3, 3>().noalias() = Q.transpose() * (Iw * Q_dot + skew(w) * IwQ);

  out.G0.head<3>() = Vec3::Zero() - mass * model.gravity;  // (0 - x: no "-0" in outputs)
  out.G0.tail<3>().setZero();
}

void nominal_terms(const PlatformModel& model, const Vec6& q, const Vec6& q_dot,
                   NominalTerms& out) {
  LegKinematics kin;
  nominal_terms(model, q, q_dot, out, kin);
}

}  // namespace stewartlab
