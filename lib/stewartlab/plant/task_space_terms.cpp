#include "stewartlab/plant/task_space_terms.hpp"

#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/geometry/rotation.hpp"
#include "stewartlab/geometry/universal_joint.hpp"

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

// Written out in n, u and their rates (n . n_dot = n . u = 0, u_dot = e x n_dot), with
// a_l = c_l / l, a_u = 1 - c_u / l, rate = l_dot / l and h = n_dot - rate n, K and D are an
// isotropic part plus rank-one terms, so that no 3x3 product is left per leg:
//   K = alpha I + gamma n n^T + beta u u^T,
//       alpha = m_l a_l^2 + m_u a_u^2 + I_t / l^2,  gamma = m_u - alpha,  beta = k kappa,
//   D = delta (rate I + h n^T) + d_up n n_dot^T + kappa (u z^T - nu skew(n)),
//       delta = m_u (1 - a_u) a_u - m_l a_l^2 - I_t / l^2,  d_up = m_u (1 - a_u),
//       kappa = k I_a / l^2,  nu = u . n_dot,  z = (k_dot - rate k) u + k u_dot.
// K: W^T I_w W = (I_t (I - n n^T) + k^2 I_a u u^T) / l^2. D: the parts' A A_dot give the
// delta and d_up terms less I_t / l^2; for the rest, the leg's w = W v_t has w . n = k nu,
// w - (w . n) n = n x n_dot = m and w x n = n_dot, and skew(a) skew(b) = b a^T - (a . b) I
// reduce W^T (I_w W_dot + skew(w) I_w W) l^2 to
//   -I_t (rate I + h n^T) + k I_t nu skew(n) + k (I_t + I_a) (u m^T - m u^T) + k I_a u z^T,
// where u m^T - m u^T = skew(m x u) = -nu skew(n).

// Where the velocity force goes: the matrix C (full_terms) or the vector C q_dot alone
// (full_dynamics, the plant's right-hand side: no 3x3 matrices for C's blocks).
struct VelocityForceSink {
  Mat6* C = nullptr;
  Vec6* C_q_dot = nullptr;
};

// skew(r) A, column by column (r x a_j): 18 products instead of a 3x3 product's 27.
Mat3 cross_columns(const Vec3& r, const Mat3& A) {
  Mat3 out;
  for (int j = 0; j < 3; ++j) out.col(j) = r.cross(A.col(j));
  return out;
}

// The six legs side by side: a value per leg, so that each step of a leg's arithmetic is one
// operation over the legs (in Eigen's packets of two) instead of six scalar ones. Element by
// element it is each leg's own arithmetic; only the sums over the legs (sum()) combine them.
using PerLeg = Eigen::Array<double, kLegCount, 1>;

// A 3-vector per leg, by component.
struct LegVectors {
  PerLeg x, y, z;

  Vec3 leg(int i) const { return Vec3(x[i], y[i], z[i]); }
  Vec3 sum() const { return Vec3(x.sum(), y.sum(), z.sum()); }
  PerLeg dot(const LegVectors& b) const { return x * b.x + y * b.y + z * b.z; }
  PerLeg dot(const Vec3& b) const { return x * b.x() + y * b.y() + z * b.z(); }
  PerLeg squared_norm() const { return x * x + y * y + z * z; }
  const PerLeg& component(int k) const { return k == 0 ? x : k == 1 ? y : z; }
};

LegVectors legs_side_by_side(const LegPoints& points) {
  LegVectors out;
  for (int i = 0; i < kLegCount; ++i) {
    out.x[i] = points[i].x();
    out.y[i] = points[i].y();
    out.z[i] = points[i].z();
  }
  return out;
}
// The operations below are always inlined: GCC does not inline these functions returning 18
// doubles by itself, and each is only a few packet operations.
EIGEN_ALWAYS_INLINE LegVectors operator+(const LegVectors& a, const LegVectors& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
EIGEN_ALWAYS_INLINE LegVectors operator-(const LegVectors& a, const LegVectors& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
EIGEN_ALWAYS_INLINE LegVectors operator*(const PerLeg& c, const LegVectors& a) {
  return {c * a.x, c * a.y, c * a.z};
}
EIGEN_ALWAYS_INLINE LegVectors operator+(const Vec3& a, const LegVectors& b) {
  return {a.x() + b.x, a.y() + b.y, a.z() + b.z};
}
EIGEN_ALWAYS_INLINE LegVectors operator-(const Vec3& a, const LegVectors& b) {
  return {a.x() - b.x, a.y() - b.y, a.z() - b.z};
}
// As Eigen's cross product, component by component.
EIGEN_ALWAYS_INLINE LegVectors cross(const LegVectors& a, const LegVectors& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
EIGEN_ALWAYS_INLINE LegVectors cross(const Vec3& a, const LegVectors& b) {
  return {a.y() * b.z - a.z() * b.y, a.z() * b.x - a.x() * b.z, a.x() * b.y - a.y() * b.x};
}
EIGEN_ALWAYS_INLINE LegVectors cross(const LegVectors& a, const Vec3& b) {
  return {a.y * b.z() - a.z * b.y(), a.z * b.x() - a.x * b.z(), a.x * b.y() - a.y * b.x()};
}

// A leg's K = alpha I + gamma n n^T + beta u u^T (the derivation above): its rank-one part.
struct LegInertia {
  double gamma, beta;
  Vec3 n, u;

  // -(K - alpha I) skew(rho) = gamma n (rho x n)^T + beta u (rho x u)^T, as
  // v^T skew(rho) = -(rho x v)^T.
  Mat3 rank_one_part_times_minus_skew(const Vec3& rho) const {
    return (gamma * n) * rho.cross(n).transpose() + (beta * u) * rho.cross(u).transpose();
  }
};

// A leg's D = isotropic I + along_n n^T + along_n_dot n_dot^T + along_z z^T + spin skew(n)
// (the derivation above), as the matrix full_terms needs (full_dynamics needs D v_t alone, which
// add_legs_velocity_force writes out).
struct LegVelocityMatrix {
  double isotropic, spin;
  Vec3 along_n, along_n_dot, along_z;
  Vec3 n, n_dot, z;

  Mat3 matrix() const {
    Mat3 D = skew(spin * n);
    D.noalias() += along_n * n.transpose();
    D.noalias() += along_n_dot * n_dot.transpose();
    D.noalias() += along_z * z.transpose();
    D.diagonal().array() += isotropic;
    return D;
  }
};

// S += x y^T on and above the diagonal alone: for the sums that are symmetric (x = c y), whose
// lower triangle is their upper one's mirror (TwistSums::inertia_blocks).
template <int N>
void add_to_upper_triangle(Eigen::Matrix<double, N, N>& S, const Eigen::Matrix<double, N, 1>& x,
                           const Eigen::Matrix<double, N, 1>& y) {
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i <= j; ++i) S(i, j) += x[i] * y[j];
  }
}

// The sums over the bodies, in the world twist V = [p_dot; w] = T q_dot with T = diag(I, Q):
// a point t = p + r moves with v_t = p_dot + w x r = B V, B = [I, -skew(r)], so
// M = T^T M_V T with M_V = [tt, tr; tr^T, rr], and the forces on q are [f; Q^T tau] for a force
// f and a torque tau about the plate centre. Likewise, as J_t = B T and J_t_dot = B_dot T + B
// T_dot, C = T^T C_V T + T^T M_V T_dot with C_V = sum B^T (D B + K B_dot). Q is applied once, at
// the end, instead of per body.
struct TwistSums {
  // M_V's parts. An isotropic K = alpha I at r adds alpha B^T B = alpha [I, -skew(r); skew(r),
  // |r|^2 I - r r^T] (skew(r)^T skew(r) = |r|^2 I - r r^T): summed as alpha, alpha r and
  // alpha r r^T, formed in the end. A rank-one c v v^T adds c [v; r x v] [v; r x v]^T
  // (B^T v = [v; r x v]) to [tt, tr; tr^T, rr] (rank_one), and a rigid body's rotational inertia
  // Iw adds to rr (rigid_inertia, kept whole: with massless legs rr is then the plate's Iw
  // exactly, as in M0). alpha_rr and rank_one hold their upper triangles alone.
  double alpha = 0.0;
  Vec3 alpha_r = Vec3::Zero();
  Mat3 alpha_rr = Mat3::Zero();
  Mat6 rank_one = Mat6::Zero();
  Mat3 rigid_inertia = Mat3::Zero();
  Vec3 velocity_force = Vec3::Zero(), velocity_torque = Vec3::Zero();  // C q_dot's
  Vec3 weight = Vec3::Zero(), weight_torque = Vec3::Zero();            // -G's
  // C_V's blocks (full_terms only) less K's isotropic part (velocity_coupling_block and
  // evaluate's spun_inertia add it); the rigid bodies' C_V part skew(w) Iw is applied at the end
  // (as nominal_terms does, so that the plate alone is C0).
  Mat3 c_tt = Mat3::Zero(), c_tr = Mat3::Zero(), c_rt = Mat3::Zero(), c_rr = Mat3::Zero();

  void add_isotropic_inertia_at(double a, const Vec3& r) {
    alpha += a;
    const Vec3 a_r = a * r;
    alpha_r += a_r;
    add_to_upper_triangle(alpha_rr, a_r, r);
  }
  // M_V = [translation, coupling; coupling^T, rotation], from the sums' upper triangles.
  struct Blocks {
    Mat3 translation, coupling, rotation;
  };
  Blocks inertia_blocks() const {
    const Mat6 rank_one_whole = rank_one.selfadjointView<Eigen::Upper>();
    Blocks b;
    b.translation = rank_one_whole.topLeftCorner<3, 3>();
    b.translation.diagonal().array() += alpha;
    b.coupling = rank_one_whole.topRightCorner<3, 3>() - skew(alpha_r);
    b.rotation = rank_one_whole.bottomRightCorner<3, 3>() - alpha_rr_whole() + rigid_inertia;
    b.rotation.diagonal().array() += alpha_rr.trace();
    return b;
  }
  // alpha r r^T whole (spun_inertia in evaluate).
  Mat3 alpha_rr_whole() const { return alpha_rr.selfadjointView<Eigen::Upper>(); }

  // C_V += B^T (D B + K B_dot) with B_dot = [0, -skew(w x r)]: D B + K B_dot = [D, X] with
  // X = -D skew(r) - K skew(w x r), and B^T [D, X] = [D, X; skew(r) D, skew(r) X].
  // Here K's rank-one part alone, as -K' skew(w x r) (LegInertia).
  void add_velocity_matrix_at(const Mat3& D, const Mat3& rank_one_K_rate, const Vec3& r) {
    const Mat3 X = cross_columns(r, D.transpose()).transpose() + rank_one_K_rate;
    c_tt += D;
    c_tr += X;
    c_rt += cross_columns(r, D);
    c_rr += cross_columns(r, X);
  }
  // K's isotropic part: X gets -alpha skew(w x r), summed -skew(w x alpha_r), and skew(r) X
  // gets -alpha skew(r) skew(w x r) = -alpha (w x r) r^T (r . (w x r) = 0), summed
  // -skew(w) alpha_rr (added with the rigid bodies' skew(w) Iw in evaluate).
  Mat3 velocity_coupling_block(const Vec3& w) const { return c_tr - skew(w.cross(alpha_r)); }

  void add_velocity_force_at(const Vec3& f, const Vec3& r) {
    velocity_force += f;
    velocity_torque += r.cross(f);
  }
  void add_weight_at(const Vec3& f, const Vec3& r) {
    weight += f;
    weight_torque += r.cross(f);
  }
};

// What every body needs of the plate's motion at (q, q_dot).
struct PlateMotion {
  Mat3 Q, Q_dot;
  Vec3 p_dot, theta_dot, w, Q_dot_theta_dot;

  // P_dot theta_dot for the point at r: d/dt (w x r) less w_dot x r's Q theta_ddot part,
  // w x (w x r) - r x (Q_dot theta_dot).
  Vec3 point_rate_term(const Vec3& r) const {
    return w.cross(w.cross(r)) - r.cross(Q_dot_theta_dot);
  }
};

// A rigid body fixed to the plate (the plate itself, the payload): its mass centre at
// r = R c from the plate centre, its inertia (plate axes, about its mass centre) turned to world
// axes Iw, adding Q^T Iw Q to M and Q^T (Iw Q_dot + skew(w) Iw Q) to C (nominal_terms.cpp).
// Its K = mass I is isotropic: its C_V part is TwistSums' isotropic sums alone.
void add_rigid_body(double mass, const Vec3& com, const Mat3& inertia, const Vec3& g, const Mat3& R,
                    const PlateMotion& motion, const VelocityForceSink& sink, TwistSums& sums) {
  const Vec3 r = R * com;
  sums.add_isotropic_inertia_at(mass, r);
  const Mat3 Iw = R * inertia * R.transpose();
  sums.rigid_inertia += Iw;
  if (!sink.C) {
    sums.add_velocity_force_at(mass * motion.point_rate_term(r), r);
    sums.velocity_torque += Iw * motion.Q_dot_theta_dot + motion.w.cross(Iw * motion.w);
  }
  sums.add_weight_at(mass * g, r);
}

// The legs' quantities at (q, q_dot) that their terms are written in (the derivation above),
// their masses scaled by conditions.leg_mass_scale.
struct LegTerms {
  LegVectors n, r, w_x_r, n_dot, u;  // r = R a_i, from the plate centre
  PerLeg l, l_dot, rate, k, k_dot, kappa, nu, a_l, a_u, m_l, m_u;
  PerLeg alpha, gamma, beta, delta, d_up;  // K's and D's coefficients
};

LegTerms leg_terms(const PlatformModel& model, const PlantConditions& conditions,
                   const LegVectors& e, const LegKinematics& kin, const PlateMotion& motion) {
  const double c_l = model.lower_leg.com_from_joint;
  const double c_u = model.upper_leg.com_from_joint;
  const PerLeg scale = conditions.leg_mass_scale.array();
  const PerLeg I_t =
      scale * (model.lower_leg.inertia_transverse + model.upper_leg.inertia_transverse);
  const PerLeg I_a = scale * (model.lower_leg.inertia_axial + model.upper_leg.inertia_axial);
  LegTerms t;
  t.m_l = scale * model.lower_leg.mass;
  t.m_u = scale * model.upper_leg.mass;
  t.n = legs_side_by_side(kin.axis);
  t.r = legs_side_by_side(kin.top_world);
  t.l = kin.length.array();
  t.w_x_r = cross(motion.w, t.r);
  const LegVectors v = motion.p_dot + t.w_x_r;  // v_t = p_dot + P theta_dot
  t.l_dot = t.n.dot(v);
  const PerLeg inverse_l = t.l.inverse();  // the two divisions (1 / l, 1 / (1 - s^2)) of a leg
  t.rate = t.l_dot * inverse_l;
  t.n_dot = inverse_l * (v - t.l_dot * t.n);
  t.a_l = c_l * inverse_l;
  t.a_u = 1.0 - c_u * inverse_l;
  t.u = cross(e, t.n);
  const PerLeg s = t.n.dot(e), s_dot = t.n_dot.dot(e);
  const PerLeg inverse_across = (1.0 - s * s).inverse();
  t.k = s * inverse_across;
  t.k_dot = s_dot * (1.0 + s * s) * (inverse_across * inverse_across);
  const PerLeg inverse_l_squared = inverse_l * inverse_l;
  const PerLeg transverse = I_t * inverse_l_squared;
  t.kappa = t.k * I_a * inverse_l_squared;
  t.alpha = t.m_l * t.a_l * t.a_l + t.m_u * t.a_u * t.a_u + transverse;
  t.gamma = t.m_u - t.alpha;
  t.beta = t.k * t.kappa;
  t.delta = t.m_u * (1.0 - t.a_u) * t.a_u - t.m_l * t.a_l * t.a_l - transverse;
  t.d_up = t.m_u * (1.0 - t.a_u);
  t.nu = t.u.dot(t.n_dot);
  return t;
}

// The legs' K at their top joints into M_V (TwistSums): the isotropic sums, and the rank-one
// parts' [B^T n, B^T u] diag(gamma, beta) [B^T n, B^T u]^T, B^T v = [v; r x v], summed over the
// legs entry by entry on and above the diagonal.
void add_legs_inertia(const LegTerms& t, TwistSums& sums) {
  sums.alpha += t.alpha.sum();
  const LegVectors alpha_r = t.alpha * t.r;
  sums.alpha_r += alpha_r.sum();
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i <= j; ++i) {
      sums.alpha_rr(i, j) += (alpha_r.component(i) * t.r.component(j)).sum();
    }
  }
  // The rank-one parts' twists B^T v, a row per part: [n; r x n]^T of each leg, then
  // [u; r x u]^T.
  const LegVectors r_x_n = cross(t.r, t.n), r_x_u = cross(t.r, t.u);
  Eigen::Matrix<double, 2 * kLegCount, 6> twists;
  for (int k = 0; k < 3; ++k) {
    twists.col(k) << t.n.component(k).matrix(), t.u.component(k).matrix();
    twists.col(k + 3) << r_x_n.component(k).matrix(), r_x_u.component(k).matrix();
  }
  Eigen::Matrix<double, 2 * kLegCount, 1> weights;
  weights << t.gamma.matrix(), t.beta.matrix();
  const Eigen::Matrix<double, 2 * kLegCount, 6> weighted = weights.asDiagonal() * twists;
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i <= j; ++i) sums.rank_one(i, j) += weighted.col(i).dot(twists.col(j));
  }
}

// The legs' velocity force D v_t + K (P_dot theta_dot) at their top joints (full_dynamics).
// D v_t with v_t = l_dot n + l n_dot, n . n_dot = 0, u . n = 0 and (e x n_dot) . n = -nu: D's
// isotropic and along_n terms give 2 delta l_dot n_dot, n_dot . v_t = l |n_dot|^2,
// z . v_t = nu (l k_dot - 2 l_dot k) and n x v_t = l (n x n_dot).
void add_legs_velocity_force(const LegTerms& t, const PlateMotion& motion, TwistSums& sums) {
  const PerLeg spin = t.kappa * t.nu * t.l;
  const LegVectors Dv = (2.0 * t.delta * t.l_dot) * t.n_dot +
                        (t.d_up * t.l * t.n_dot.squared_norm()) * t.n +
                        (spin * (t.k_dot - 2.0 * t.rate * t.k)) * t.u - spin * cross(t.n, t.n_dot);
  // PlateMotion::point_rate_term at each leg's top joint
  const LegVectors point_rate = cross(motion.w, t.w_x_r) - cross(t.r, motion.Q_dot_theta_dot);
  const LegVectors K_point_rate = t.alpha * point_rate + (t.gamma * t.n.dot(point_rate)) * t.n +
                                  (t.beta * t.u.dot(point_rate)) * t.u;
  const LegVectors f = Dv + K_point_rate;
  sums.velocity_force += f.sum();
  sums.velocity_torque += cross(t.r, f).sum();
}

// The legs' C_V terms (full_terms), leg by leg: D as a matrix.
void add_legs_velocity_matrices(const LegTerms& t, const LegPoints& axes, TwistSums& sums) {
  for (int i = 0; i < kLegCount; ++i) {
    const Vec3 n = t.n.leg(i), n_dot = t.n_dot.leg(i), u = t.u.leg(i);
    LegVelocityMatrix D;
    D.isotropic = t.delta[i] * t.rate[i];
    D.spin = -t.kappa[i] * t.nu[i];
    D.along_n = t.delta[i] * (n_dot - t.rate[i] * n);
    D.along_n_dot = t.d_up[i] * n;
    D.along_z = t.kappa[i] * u;
    D.n = n;
    D.n_dot = n_dot;
    D.z = (t.k_dot[i] - t.rate[i] * t.k[i]) * u + t.k[i] * axes[i].cross(n_dot);
    const LegInertia K{t.gamma[i], t.beta[i], n, u};
    sums.add_velocity_matrix_at(D.matrix(), K.rank_one_part_times_minus_skew(t.w_x_r.leg(i)),
                                t.r.leg(i));
  }
}

// The legs' weight (m_l A_l + m_u A_u) g at their top joints.
void add_legs_weight(const LegTerms& t, const Vec3& g, TwistSums& sums) {
  const PerLeg g_n = t.n.dot(g);
  const LegVectors f = (t.m_l * t.a_l + t.m_u * t.a_u) * (g - g_n * t.n) + (t.m_u * g_n) * t.n;
  sums.weight += f.sum();
  sums.weight_torque += cross(t.r, f).sum();
}

bool has_payload(const Payload& payload) {
  return payload.mass != 0.0 || !payload.inertia.isZero();
}

void evaluate(const PlatformModel& model, const PlantConditions& conditions, const LegPoints& axes,
              const Vec6& q, const Vec6& q_dot, LegKinematics& kin, Mat6& M,
              const VelocityForceSink& sink, Vec6& G, Mat6& J) {
  leg_kinematics(model, q, kin);
  J = kin.J;
  PlateMotion motion;
  motion.Q = kin.Q;
  motion.Q_dot = euler_rate_map_derivative(kin.trig, q_dot[3], q_dot[4]);
  motion.p_dot = q_dot.head<3>();
  motion.theta_dot = q_dot.tail<3>();
  motion.w = motion.Q * motion.theta_dot;
  motion.Q_dot_theta_dot = motion.Q_dot * motion.theta_dot;
  const Mat3& Q = motion.Q;
  const Vec3& w = motion.w;
  const Vec3& g = model.gravity;
  TwistSums sums;

  add_rigid_body(model.plate.mass, Vec3::Zero(), model.plate.inertia, g, kin.R, motion, sink, sums);
  const Payload& payload = conditions.payload;
  if (has_payload(payload)) {
    add_rigid_body(payload.mass, payload.com_offset, payload.inertia, g, kin.R, motion, sink, sums);
  }

  const LegTerms legs = leg_terms(model, conditions, legs_side_by_side(axes), kin, motion);
  add_legs_inertia(legs, sums);
  if (sink.C) {
    add_legs_velocity_matrices(legs, axes, sums);
  } else {
    add_legs_velocity_force(legs, motion, sums);
  }
  add_legs_weight(legs, g, sums);

  const TwistSums::Blocks blocks = sums.inertia_blocks();
  const Mat3& tr = blocks.coupling;
  const Mat3& rr = blocks.rotation;
  const Mat3 trQ = tr * Q;
  M.topLeftCorner<3, 3>() = blocks.translation;
  M.topRightCorner<3, 3>() = trQ;
  M.bottomLeftCorner<3, 3>() = trQ.transpose();
  M.bottomRightCorner<3, 3>().noalias() = Q.transpose() * (rr * Q);
  if (sink.C) {
    Mat6& C = *sink.C;
    const Mat3& Q_dot = motion.Q_dot;
    const Mat3 spun_inertia =
        sums.rigid_inertia - sums.alpha_rr_whole();  // see velocity_coupling_block
    C.topLeftCorner<3, 3>() = sums.c_tt;
    C.topRightCorner<3, 3>().noalias() = sums.velocity_coupling_block(w) * Q + tr * Q_dot;
    C.bottomLeftCorner<3, 3>().noalias() = Q.transpose() * sums.c_rt;
    C.bottomRightCorner<3, 3>().noalias() =
        Q.transpose() * (rr * Q_dot + skew(w) * (spun_inertia * Q) + sums.c_rr * Q);
  }
  if (sink.C_q_dot) {
    sink.C_q_dot->head<3>() = sums.velocity_force;
    sink.C_q_dot->tail<3>().noalias() = Q.transpose() * sums.velocity_torque;
  }
  G.head<3>() = Vec3::Zero() - sums.weight;  // (0 - x: no "-0" in outputs)
  G.tail<3>().noalias() = Q.transpose() * (Vec3::Zero() - sums.weight_torque);
}

}  // namespace

double platform_energy(const PlatformModel& model, const PlantConditions& conditions,
                       const LegKinematics& kin, const Vec6& q, const Vec6& q_dot, const Mat6& M) {
  // The potential -m g . x of each mass centre x: the plate's and payload's at p + R c, a leg's
  // lower and upper parts' at b + c_l n and b + (l - c_u) n.
  const Vec3& g = model.gravity;
  double potential = 0.0;
  potential -= model.plate.mass * g.dot(q.head<3>());
  const Payload& payload = conditions.payload;
  if (has_payload(payload))
    potential -= payload.mass * g.dot(q.head<3>() + kin.R * payload.com_offset);
  for (int i = 0; i < kLegCount; ++i) {
    const double scale = conditions.leg_mass_scale[i];
    const double m_l = scale * model.lower_leg.mass;
    const double m_u = scale * model.upper_leg.mass;
    const Vec3& n = kin.axis[i];
    const Vec3& b = model.base_points[i];
    const double l = kin.length[i];
    potential -= g.dot(m_l * (b + model.lower_leg.com_from_joint * n) +
                       m_u * (b + (l - model.upper_leg.com_from_joint) * n));
  }
  return 0.5 * q_dot.dot(M * q_dot) + potential;
}

void full_terms(const PlatformModel& model, const PlantConditions& conditions,
                const LegPoints& axes, const Vec6& q, const Vec6& q_dot, FullTerms& out,
                LegKinematics& kin) {
  VelocityForceSink sink;
  sink.C = &out.C;
  evaluate(model, conditions, axes, q, q_dot, kin, out.M, sink, out.G, out.J);
  out.energy = platform_energy(model, conditions, kin, q, q_dot, out.M);
}

void full_dynamics(const PlatformModel& model, const PlantConditions& conditions,
                   const LegPoints& axes, const Vec6& q, const Vec6& q_dot, FullDynamics& out,
                   LegKinematics& kin) {
  VelocityForceSink sink;
  sink.C_q_dot = &out.C_q_dot;
  evaluate(model, conditions, axes, q, q_dot, kin, out.M, sink, out.G, out.J);
}

void full_terms(const PlatformModel& model, const PlantConditions& conditions, const Vec6& q,
                const Vec6& q_dot, FullTerms& out) {
  LegKinematics kin;
  full_terms(model, conditions, universal_first_axes(model), q, q_dot, out, kin);
}

}  // namespace stewartlab
