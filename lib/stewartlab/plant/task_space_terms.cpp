#include "stewartlab/plant/task_space_terms.hpp"

#include "stewartlab/geometry/rotation.hpp"
#include "stewartlab/geometry/universal_joint.hpp"
#include "stewartlab/nominal/nominal_terms.hpp"

namespace stewartlab {
namespace {

// Derivation. Every body b has a mass-centre velocity v_b and an angular velocity w_b linear in
// q_dot: [v_b; w_b] = J_b q_dot. Lagrange's equations of T = 1/2 sum V_b^T M_b V_b give
//   M = sum J_b^T M_b J_b,   C = sum J_b^T (M_b J_b_dot + [0; skew(w_b) I_b] J_b)
// with M_b = diag(m_b, I_b) in world axes (Newton-Euler projected on q_dot); M_dot - 2 C is then
// skew-symmetric body by body, as for the plate alone (nominal_terms.cpp).
//
// A leg's two parts move with its top joint t = p + R a_i, whose velocity is
// v_t = J_t q_dot, J_t = [I, P], P = -skew(R a_i) Q. With l the leg length, n its axis,
// l_dot = n . v_t and n_dot = (I - n n^T) v_t / l:
//   lower part, mass centre b + c_l n:       v = A_l v_t,  A_l = (c_l / l) (I - n n^T)
//   upper part, mass centre b + (l - c_u) n: v = A_u v_t,  A_u = (c_u / l) n n^T + (1 - c_u / l) I
// Both parts turn with the universal joint. Its first axis e is fixed in the base and its second
// is perpendicular to e and n, so w = alpha e + beta (e x n): the leg's spin about its own axis
// is not free but set by the joint. Its part across n is n x n_dot, so with s = e . n,
//   w = W v_t,  W = (I + k n e^T) skew(n) / l,  k = s / (1 - s^2).
// The parts are axisymmetric, so their world inertia I_t (I - n n^T) + I_a n n^T needs n alone.
// (Below, these products are written out in n, n_dot and u = e x n.) Per leg, with K = m_l A_l^2 +
// m_u A_u^2 + W^T I_w W and D = m_l A_l A_l_dot + m_u A_u A_u_dot + W^T (I_w W_dot + skew(w) I_w
// W):
//   M += J_t^T K J_t,   C += J_t^T (D J_t + K J_t_dot),   G -= J_t^T (m_l A_l + m_u A_u) g.

// Where the velocity force goes: the matrix C (full_terms) or the vector C q_dot alone
// (full_dynamics, the plant's right-hand side: no 3x3 products for C's blocks).
struct VelocityForceSink {
  Mat6* C = nullptr;
  Vec6* C_q_dot = nullptr;
};

// Adds J_t^T K J_t to M and the body's velocity force to the sink, for J_t = [I, P],
// J_t_dot = [0, P_dot]: C += J_t^T (D J_t + K J_t_dot), or C q_dot += J_t^T (D v_t + K P_dot
// theta_dot) with D v_t given.
void add_through_top_joint(const Mat3& K, const Mat3& P, Mat6& M) {
  const Mat3 KP = K * P;
  M.topLeftCorner<3, 3>() += K;
  M.topRightCorner<3, 3>() += KP;
  M.bottomLeftCorner<3, 3>() += KP.transpose();
  M.bottomRightCorner<3, 3>().noalias() += P.transpose() * KP;
}

void add_velocity_force(const Mat3& K, const Mat3& D, const Mat3& P, const Mat3& P_dot, Mat6& C) {
  const Mat3 right = D * P + K * P_dot;
  C.topLeftCorner<3, 3>() += D;
  C.topRightCorner<3, 3>() += right;
  C.bottomLeftCorner<3, 3>().noalias() += P.transpose() * D;
  C.bottomRightCorner<3, 3>().noalias() += P.transpose() * right;
}

void add_velocity_force(const Vec3& force, const Mat3& P, Vec6& C_q_dot) {
  C_q_dot.head<3>() += force;
  C_q_dot.tail<3>().noalias() += P.transpose() * force;
}

void evaluate(const PlatformModel& model, const PlantConditions& conditions, const LegPoints& axes,
              const Vec6& q, const Vec6& q_dot, LegKinematics& kin, Mat6& M,
              const VelocityForceSink& sink, Vec6& G, Mat6& J, double& energy) {
  NominalTerms plate;
  nominal_terms(model, q, q_dot, plate, kin);
  M = plate.M0;
  if (sink.C) *sink.C = plate.C0;
  if (sink.C_q_dot) sink.C_q_dot->noalias() = plate.C0 * q_dot;
  G = plate.G0;
  J = plate.J;
  const Vec3& g = model.gravity;
  double potential = -model.plate.mass * g.dot(q.head<3>());

  const Mat3 Q = euler_rate_map(q[3], q[4]);
  const Mat3 Q_dot = euler_rate_map_derivative(q[3], q[4], q_dot[3], q_dot[4]);
  const Vec3 p_dot = q_dot.head<3>();
  const Vec3 theta_dot = q_dot.tail<3>();
  const Vec3 w = Q * theta_dot;
  const Vec3 Q_dot_theta_dot = Q_dot * theta_dot;

  // The payload: a rigid body on the plate, its mass centre at t = p + R c like a top joint.
  const Payload& payload = conditions.payload;
  if (payload.mass != 0.0 || !payload.inertia.isZero()) {
    const Vec3 r = kin.R * payload.com_offset;
    const Mat3 P = -skew(r) * Q;
    const Mat3 K = payload.mass * Mat3::Identity();
    add_through_top_joint(K, P, M);
    const Mat3 Iw = kin.R * payload.inertia * kin.R.transpose();
    M.bottomRightCorner<3, 3>().noalias() += Q.transpose() * Iw * Q;
    if (sink.C) {
      const Mat3 P_dot = -skew(w.cross(r)) * Q - skew(r) * Q_dot;
      add_velocity_force(K, Mat3::Zero(), P, P_dot, *sink.C);
      sink.C->bottomRightCorner<3, 3>().noalias() +=
          Q.transpose() * (Iw * Q_dot + skew(w) * Iw * Q);
    } else {
      // P_dot theta_dot = w x (w x r) - r x (Q_dot theta_dot)
      const Vec3 P_dot_theta_dot = w.cross(w.cross(r)) - r.cross(Q_dot_theta_dot);
      add_velocity_force(payload.mass * P_dot_theta_dot, P, *sink.C_q_dot);
      sink.C_q_dot->tail<3>().noalias() += Q.transpose() * (Iw * Q_dot_theta_dot + w.cross(Iw * w));
    }
    G.head<3>() -= payload.mass * g;
    G.tail<3>().noalias() -= payload.mass * (P.transpose() * g);
    potential -= payload.mass * g.dot(q.head<3>() + r);
  }

  const double c_l = model.lower_leg.com_from_joint;
  const double c_u = model.upper_leg.com_from_joint;
  const Mat3 I3 = Mat3::Identity();
  for (int i = 0; i < kLegCount; ++i) {
    const double scale = conditions.leg_mass_scale[i];
    const double m_l = scale * model.lower_leg.mass;
    const double m_u = scale * model.upper_leg.mass;
    const double I_t =
        scale * (model.lower_leg.inertia_transverse + model.upper_leg.inertia_transverse);
    const double I_a = scale * (model.lower_leg.inertia_axial + model.upper_leg.inertia_axial);
    const Vec3& n = kin.axis[i];
    const Vec3& r = kin.top_world[i];
    const double l = kin.length[i];
    const Mat3 P = -skew(r) * Q;
    const Vec3 v = p_dot + P * theta_dot;
    const double l_dot = n.dot(v);
    const double rate = l_dot / l;
    const Vec3 n_dot = (v - l_dot * n) / l;
    const Mat3 nn = n * n.transpose();
    const Mat3 across = I3 - nn;

    // A_l = a_l across, A_u = nn + a_u across; their products with themselves and with their
    // rates reduce to these, as n . n_dot = 0.
    const double a_l = c_l / l, a_u = 1.0 - c_u / l;
    // W = (skew(n) + k n u^T) / l with u = e x n; W^T I_w W = (I_t across + k^2 I_a u u^T) / l^2.
    const Vec3& e = axes[i];
    const Vec3 u = e.cross(n), u_dot = e.cross(n_dot);
    const double s = e.dot(n), s_dot = e.dot(n_dot);
    const double k = s / (1.0 - s * s);
    const double k_dot = s_dot * (1.0 + s * s) / ((1.0 - s * s) * (1.0 - s * s));
    const Mat3 W = (skew(n) + k * n * u.transpose()) / l;
    const Mat3 Iw = I_t * I3 + (I_a - I_t) * nn;

    const Mat3 K = (m_l * a_l * a_l + m_u * a_u * a_u + I_t / (l * l)) * across + m_u * nn +
                   (k * k * I_a / (l * l)) * u * u.transpose();
    add_through_top_joint(K, P, M);
    const double d_across = m_u * (1.0 - a_u) * a_u - m_l * a_l * a_l;
    const double d_up = m_u * (1.0 - a_u);
    if (sink.C) {
      const Mat3 W_dot =
          -rate * W +
          (skew(n_dot) + (k_dot * n + k * n_dot) * u.transpose() + k * n * u_dot.transpose()) / l;
      const Mat3 IwW = (I_t * skew(n) + (k * I_a) * n * u.transpose()) / l;
      Mat3 D = d_across * (rate * across + n_dot * n.transpose()) + d_up * n * n_dot.transpose();
      D.noalias() += W.transpose() * (Iw * W_dot + skew(W * v) * IwW);
      const Mat3 P_dot = -skew(w.cross(r)) * Q - skew(r) * Q_dot;
      add_velocity_force(K, D, P, P_dot, *sink.C);
    } else {
      // D v_t + K P_dot theta_dot, with W_dot v_t and w_leg = W v_t as vectors.
      const Vec3 w_leg = W * v;
      const Vec3 W_dot_v = -rate * w_leg + (n_dot.cross(v) + (k_dot * u.dot(v)) * n +
                                            (k * u.dot(v)) * n_dot + (k * u_dot.dot(v)) * n) /
                                               l;
      const Vec3 P_dot_theta_dot = w.cross(w.cross(r)) - r.cross(Q_dot_theta_dot);
      const Vec3 force =
          d_across * (rate * (v - n.dot(v) * n) + n.dot(v) * n_dot) + (d_up * n_dot.dot(v)) * n +
          W.transpose() * (Iw * W_dot_v + w_leg.cross(Iw * w_leg)) + K * P_dot_theta_dot;
      add_velocity_force(force, P, *sink.C_q_dot);
    }

    const double g_n = n.dot(g);
    const Vec3 weight = (m_l * a_l + m_u * a_u) * (g - g_n * n) + (m_u * g_n) * n;
    G.head<3>() -= weight;
    G.tail<3>().noalias() -= P.transpose() * weight;
    const Vec3& b = model.base_points[i];
    potential -= g.dot(m_l * (b + c_l * n) + m_u * (b + (l - c_u) * n));
  }
  energy = 0.5 * q_dot.dot(M * q_dot) + potential;
}

}  // namespace

void full_terms(const PlatformModel& model, const PlantConditions& conditions,
                const LegPoints& axes, const Vec6& q, const Vec6& q_dot, FullTerms& out,
                LegKinematics& kin) {
  VelocityForceSink sink;
  sink.C = &out.C;
  evaluate(model, conditions, axes, q, q_dot, kin, out.M, sink, out.G, out.J, out.energy);
}

void full_dynamics(const PlatformModel& model, const PlantConditions& conditions,
                   const LegPoints& axes, const Vec6& q, const Vec6& q_dot, FullDynamics& out,
                   LegKinematics& kin) {
  VelocityForceSink sink;
  sink.C_q_dot = &out.C_q_dot;
  evaluate(model, conditions, axes, q, q_dot, kin, out.M, sink, out.G, out.J, out.energy);
}

void full_terms(const PlatformModel& model, const PlantConditions& conditions, const Vec6& q,
                const Vec6& q_dot, FullTerms& out) {
  LegKinematics kin;
  full_terms(model, conditions, universal_first_axes(model), q, q_dot, out, kin);
}

}  // namespace stewartlab
