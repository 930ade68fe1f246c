#include "stewartlab/plant/closed_chain.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <sstream>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/geometry/rotation.hpp"
#include "stewartlab/geometry/universal_joint.hpp"
#include "stewartlab/geometry/workspace.hpp"

namespace stewartlab {
namespace {

SimTK::Vec3 to_simtk(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

Eigen::MatrixXd to_eigen(const SimTK::Matrix& m) {
  Eigen::MatrixXd out(m.nrow(), m.ncol());
  for (int i = 0; i < m.nrow(); ++i)
    for (int j = 0; j < m.ncol(); ++j) out(i, j) = m(i, j);
  return out;
}

Eigen::VectorXd to_eigen(const SimTK::Vector& v) {
  Eigen::VectorXd out(v.size());
  for (int i = 0; i < v.size(); ++i) out[i] = v[i];
  return out;
}

SimTK::Mat33 to_simtk(const Mat3& m) {
  SimTK::Mat33 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = m(i, j);
  return out;
}

// The Universal joint's frame at a base point: x = rev1 = unit(n x z), y = rev2 =
// -unit(rev1 x n) (the demo's axes), z = x cross y = n, the leg axis at home.
SimTK::Rotation universal_frame(const Vec3& n) {
  const Vec3 rev1 = universal_first_axis(n);
  const Vec3 rev2 = -rev1.cross(n).normalized();
  SimTK::Mat33 m;
  m.col(0) = to_simtk(rev1);
  m.col(1) = to_simtk(rev2);
  m.col(2) = to_simtk(rev1.cross(rev2));
  return SimTK::Rotation(m, true);
}

// A slender leg part on the leg axis (body z), mass centre at `com` along it.
SimTK::MassProperties leg_part_mass(const LegPart& part, double scale, double com) {
  const double mass = scale * part.mass;
  const SimTK::Vec3 c(0, 0, com);
  const SimTK::Inertia about_com(scale * part.inertia_transverse, scale * part.inertia_transverse,
                                 scale * part.inertia_axial);
  return SimTK::MassProperties(mass, c, about_com.shiftFromMassCenter(c, mass));
}

// Plate plus payload, about the plate's frame origin (the plate's own mass centre).
SimTK::MassProperties plate_mass(const RigidBody& plate, const Payload& payload) {
  const double mass = plate.mass + payload.mass;
  const SimTK::Vec3 c = to_simtk(payload.com_offset);
  SimTK::Inertia inertia(to_simtk(plate.inertia));
  if (payload.mass > 0.0) {
    inertia += SimTK::Inertia(to_simtk(payload.inertia)).shiftFromMassCenter(c, payload.mass);
  }
  return SimTK::MassProperties(mass, (payload.mass / mass) * c, inertia);
}

}  // namespace

// All leg forces of the plant: the held actuator command (a discrete State variable), Coulomb
// friction against the leg rate (continuous in time) and the external pulse f_d(t). They act
// along each prismatic joint, or with massless legs along the leg line on the plate.
class LegForceElement final : public SimTK::Force::Custom::Implementation {
 public:
  explicit LegForceElement(const ClosedChain& chain) : chain_(chain) {}

  void realizeTopology(SimTK::State& state) const override {
    actuator_index_ = chain_.forces_.allocateDiscreteVariable(state, SimTK::Stage::Dynamics,
                                                              new SimTK::Value<Vec6>(Vec6::Zero()));
  }

  const Vec6& actuator(const SimTK::State& state) const {
    return SimTK::Value<Vec6>::downcast(chain_.forces_.getDiscreteVariable(state, actuator_index_));
  }
  Vec6& upd_actuator(SimTK::State& state) const {
    return SimTK::Value<Vec6>::updDowncast(
        chain_.forces_.updDiscreteVariable(state, actuator_index_));
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
    const PlantConditions& c = chain_.conditions_;
    Vec6 leg_rate;
    LegPoints axis, top;
    if (chain_.has_leg_bodies_) {
      for (int i = 0; i < kLegCount; ++i) leg_rate[i] = chain_.upper_[i].getOneU(state, 0);
    } else {
      const SimTK::Transform& X = chain_.plate_.getBodyTransform(state);
      const Vec3 w = to_eigen(chain_.plate_.getBodyAngularVelocity(state));
      const Vec3 v = to_eigen(chain_.plate_.getBodyOriginVelocity(state));
      for (int i = 0; i < kLegCount; ++i) {
        top[i] = to_eigen(X.R() * to_simtk(chain_.model_.top_points[i]));
        axis[i] = (to_eigen(X.p()) + top[i] - chain_.model_.base_points[i]).normalized();
        leg_rate[i] = axis[i].dot(v + w.cross(top[i]));
      }
    }
    const Vec6 total =
        actuator(state) + c.friction.force(leg_rate) + c.disturbance.force(state.getTime());
    for (int i = 0; i < kLegCount; ++i) {
      if (chain_.has_leg_bodies_) {
        chain_.upper_[i].applyOneMobilityForce(state, 0, total[i], mobility_forces);
      } else {
        chain_.plate_.applyForceToBodyPoint(state, to_simtk(chain_.model_.top_points[i]),
                                            to_simtk(Vec3(total[i] * axis[i])), body_forces);
      }
    }
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  const ClosedChain& chain_;
  mutable SimTK::DiscreteVariableIndex actuator_index_;
};

ClosedChain::ClosedChain(const PlatformModel& model, const PlantConditions& conditions)
    : model_(model), conditions_(conditions), matter_(system_), forces_(system_) {
  const Vec6& scale = conditions.leg_mass_scale;
  if (!(scale.minCoeff() >= 0.0)) throw InputError("leg_mass_scale must be >= 0");
  // Every leg alike: all with massive parts, or all massless (scale 0 on every leg).
  const bool lower_massive = scale.minCoeff() * model.lower_leg.mass > 0.0;
  const bool upper_massive = scale.minCoeff() * model.upper_leg.mass > 0.0;
  if (scale.maxCoeff() > 0.0 && !(scale.minCoeff() > 0.0)) {
    throw InputError("leg_mass_scale must be 0 on every leg or on none");
  }
  if (lower_massive != upper_massive) {
    throw InputError(model.source +
                     ": the Simbody plant needs both leg parts with mass, or "
                     "both massless (a massless terminal body makes the mass matrix singular)");
  }
  has_leg_bodies_ = lower_massive;

  SimTK::Force::Gravity(forces_, matter_, to_simtk(model.gravity));
  const SimTK::Body::Rigid plate(plate_mass(model.plate, conditions.payload));
  LegKinematics home;
  leg_kinematics(model, model.home_pose, home);
  home_length_ = home.length;
  if (!has_leg_bodies_) {
    plate_ =
        SimTK::MobilizedBody::Free(matter_.Ground(), SimTK::Transform(), plate, SimTK::Transform());
  } else {
    // The slider's x axis is turned onto the leg axis (body z) on both sides.
    const SimTK::Rotation slider_frame(-SimTK::Pi / 2, SimTK::YAxis);
    for (int i = 0; i < kLegCount; ++i) {
      const double L = home.length[i];
      universal_frame_[i] = universal_frame(home.axis[i]);
      const SimTK::Body::Rigid lower(
          leg_part_mass(model.lower_leg, scale[i], model.lower_leg.com_from_joint));
      const SimTK::Body::Rigid upper(
          leg_part_mass(model.upper_leg, scale[i], L - model.upper_leg.com_from_joint));
      lower_[i] = SimTK::MobilizedBody::Universal(
          matter_.Ground(), SimTK::Transform(universal_frame_[i], to_simtk(model.base_points[i])),
          lower, SimTK::Transform());
      // At slider q = 0 the upper part's frame is the lower part's: its top joint sits at
      // (0, 0, L), so the leg length is L + q and its rate the slider's u.
      upper_[i] = SimTK::MobilizedBody::Slider(lower_[i], SimTK::Transform(slider_frame), upper,
                                               SimTK::Transform(slider_frame));
    }
    // The Ball's frame on leg 1 is aligned with Ground at home, so that its rotation is the
    // plate's orientation relative to the leg.
    plate_ = SimTK::MobilizedBody::Ball(
        upper_[0], SimTK::Transform(~universal_frame_[0], SimTK::Vec3(0, 0, home.length[0])), plate,
        SimTK::Transform(to_simtk(model.top_points[0])));
    for (int i = 1; i < kLegCount; ++i) {
      balls_.emplace_back(upper_[i], SimTK::Vec3(0, 0, home.length[i]), plate_,
                          to_simtk(model.top_points[i]));
    }
  }
  auto* element = new LegForceElement(*this);
  SimTK::Force::Custom(forces_, element);  // the subsystem owns the element
  leg_forces_ = element;
  system_.realizeTopology();
}

ClosedChain::~ClosedChain() = default;

void ClosedChain::set_actuator_forces(SimTK::State& state, const Vec6& f) const {
  leg_forces_->upd_actuator(state) = f;
}

const Vec6& ClosedChain::actuator_forces(const SimTK::State& state) const {
  return leg_forces_->actuator(state);
}

double ClosedChain::constraint_error(const SimTK::State& state) const {
  double worst = 0.0;
  if (has_leg_bodies_) {
    for (const auto& ball : balls_) worst = std::max(worst, ball.getPositionErrors(state).norm());
  }
  return worst;
}

SimTK::State ClosedChain::assemble(const Vec6& q, const Vec6& q_dot, double tolerance) const {
  const LegKinematics kin = reachable_leg_kinematics(model_, q, "cannot assemble the plant");
  SimTK::State state = system_.getDefaultState();
  system_.realizeModel(state);
  const SimTK::Rotation R(to_simtk(kin.R), true);
  if (!has_leg_bodies_) {
    plate_.setQToFitTransform(state, SimTK::Transform(R, to_simtk(Vec3(q.head<3>()))));
  } else {
    // Inverse kinematics gives every joint coordinate directly; the Assembler then only
    // polishes, with leg 1 and the plate locked so that the pose is exactly the one asked for.
    for (int i = 0; i < kLegCount; ++i) {
      const SimTK::Vec3 v = ~universal_frame_[i] * to_simtk(kin.axis[i]);
      // Rx(q0) Ry(q1) z = (sin q1, -sin q0 cos q1, cos q0 cos q1)
      lower_[i].setOneQ(state, 0, std::atan2(-v[1], v[2]));
      lower_[i].setOneQ(state, 1, std::asin(std::clamp(v[0], -1.0, 1.0)));
      upper_[i].setOneQ(state, 0, kin.length[i] - home_length_[i]);
    }
    system_.realize(state, SimTK::Stage::Position);
    const SimTK::Rotation R_ball = upper_[0].getBodyRotation(state) * ~universal_frame_[0];
    plate_.setQToFitRotation(state, ~R_ball * R);
    system_.realize(state, SimTK::Stage::Position);
    SimTK::Assembler assembler(system_);
    assembler.setErrorTolerance(tolerance);
    assembler.setAccuracy(tolerance);
    assembler.lockMobilizer(lower_[0].getMobilizedBodyIndex());
    assembler.lockMobilizer(upper_[0].getMobilizedBodyIndex());
    assembler.lockMobilizer(plate_.getMobilizedBodyIndex());
    assembler.assemble(state);
  }
  system_.realize(state, SimTK::Stage::Position);
  const double error = constraint_error(state);
  if (!(error <= 10.0 * tolerance)) {
    std::ostringstream msg;
    msg << "assembly left a constraint error of " << error << " m (tolerance " << tolerance
        << " m)";
    throw KinematicsError(msg.str());
  }
  set_task_rates(state, q_dot);
  return state;
}

void ClosedChain::set_task_rates(SimTK::State& state, const Vec6& q_dot) const {
  state.updU() = 0.0;
  if (!has_leg_bodies_) {
    const SimTK::Vec3 angles = plate_.getBodyRotation(state).convertRotationToBodyFixedXYZ();
    const Vec3 w = euler_rate_map(angles[0], angles[1]) * q_dot.tail<3>();
    plate_.setUToFitVelocity(state,
                             SimTK::SpatialVec(to_simtk(w), to_simtk(Vec3(q_dot.head<3>()))));
    system_.realize(state, SimTK::Stage::Velocity);
    return;
  }
  // The slider rates are the leg rates J q_dot; every other speed follows from the velocity
  // constraints G u = 0 (a square system while J is regular).
  const SimTK::Transform& X = plate_.getBodyTransform(state);
  const SimTK::Vec3 angles = X.R().convertRotationToBodyFixedXYZ();
  Vec6 q;
  q << X.p()[0], X.p()[1], X.p()[2], angles[0], angles[1], angles[2];
  const Vec6 leg_rate = jacobian(model_, q) * q_dot;
  std::array<int, kLegCount> slider_u;
  for (int i = 0; i < kLegCount; ++i) {
    upper_[i].setOneU(state, 0, leg_rate[i]);
    slider_u[i] = upper_[i].getFirstUIndex(state);
  }
  auto is_slider = [&](int j) {
    return std::find(slider_u.begin(), slider_u.end(), j) != slider_u.end();
  };
  SimTK::Matrix G_simtk;
  matter_.calcG(state, G_simtk);
  const Eigen::MatrixXd G = to_eigen(G_simtk);
  const int nu = state.getNU();
  Eigen::MatrixXd G_other(G.rows(), nu - kLegCount);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(G.rows());
  for (int j = 0, c = 0; j < nu; ++j) {
    if (is_slider(j)) {
      rhs -= G.col(j) * state.getU()[j];
    } else {
      G_other.col(c++) = G.col(j);
    }
  }
  const Eigen::VectorXd u_other = G_other.partialPivLu().solve(rhs);
  int c = 0;
  for (int j = 0; j < nu; ++j) {
    if (!is_slider(j)) state.updU()[j] = u_other[c++];
  }
  system_.realize(state, SimTK::Stage::Velocity);
}

void ClosedChain::read(const SimTK::State& state, PlantState& out) const {
  system_.realize(state, SimTK::Stage::Dynamics);
  const SimTK::Transform& X = plate_.getBodyTransform(state);
  const SimTK::Vec3 angles = X.R().convertRotationToBodyFixedXYZ();
  out.t = state.getTime();
  out.q << X.p()[0], X.p()[1], X.p()[2], angles[0], angles[1], angles[2];
  const Vec3 w = to_eigen(plate_.getBodyAngularVelocity(state));
  out.q_dot.head<3>() = to_eigen(plate_.getBodyOriginVelocity(state));
  out.q_dot.tail<3>() = euler_rate_map(angles[0], angles[1]).partialPivLu().solve(w);
  LegKinematics kin;
  leg_kinematics(model_, out.q, kin);
  out.leg_length = kin.length;
  out.leg_rate = kin.J * out.q_dot;
  out.actuator_force = actuator_forces(state);
  out.friction_force = conditions_.friction.force(out.leg_rate);
  out.disturbance_force = conditions_.disturbance.force(out.t);
  out.constraint_error = constraint_error(state);
  out.energy = system_.calcEnergy(state);
}

Vec6 ClosedChain::task_acceleration(const SimTK::State& state) const {
  system_.realize(state, SimTK::Stage::Acceleration);
  PlantState now;
  read(state, now);
  const double alpha = now.q[3], beta = now.q[4];
  // w = Q theta_dot, so theta_ddot = Q^-1 (w_dot - Q_dot theta_dot).
  const Vec3 w_dot = to_eigen(plate_.getBodyAngularAcceleration(state));
  const Mat3 Q_dot = euler_rate_map_derivative(alpha, beta, now.q_dot[3], now.q_dot[4]);
  Vec6 q_ddot;
  q_ddot.head<3>() = to_eigen(plate_.getBodyOriginAcceleration(state));
  q_ddot.tail<3>() =
      euler_rate_map(alpha, beta).partialPivLu().solve(w_dot - Q_dot * now.q_dot.tail<3>());
  return q_ddot;
}

Vec6 ClosedChain::static_forces(const Vec6& q) const {
  // Statics under gravity alone: a chain without friction and disturbance.
  PlantConditions quiet = conditions_;
  quiet.friction = {};
  quiet.disturbance = {};
  const ClosedChain chain(model_, quiet);
  SimTK::State state = chain.assemble(q, Vec6::Zero());
  const int nu = state.getNU();
  const SimTK::Vector no_udot(nu, 0.0);
  // With u = 0 and udot = 0 the residual of inverse dynamics is minus the applied force.
  auto applied = [&](const Vec6& actuator) {
    chain.set_actuator_forces(state, actuator);
    chain.system_.realize(state, SimTK::Stage::Dynamics);
    SimTK::Vector residual;
    chain.matter_.calcResidualForceIgnoringConstraints(
        state, chain.system_.getMobilityForces(state, SimTK::Stage::Dynamics),
        chain.system_.getRigidBodyForces(state, SimTK::Stage::Dynamics), no_udot, residual);
    return Eigen::VectorXd(-to_eigen(residual));
  };
  const Eigen::VectorXd gravity = applied(Vec6::Zero());
  SimTK::Matrix G;
  chain.matter_.calcG(state, G);
  const int m = G.nrow();
  // Rest needs B f + gravity - G^T lambda = 0, B's columns the generalized force of a unit
  // force on each leg. Unknowns: the six forces and the m multipliers (nu = 6 + m).
  Eigen::MatrixXd A(nu, 6 + m);
  for (int i = 0; i < kLegCount; ++i) A.col(i) = applied(Vec6::Unit(i)) - gravity;
  A.rightCols(m) = -to_eigen(G).transpose();
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(-gravity);
  return x.head<6>();
}

Mat6 ClosedChain::task_inertia(const Vec6& q) const {
  SimTK::State state = assemble(q, Vec6::Zero());
  const int nu = state.getNU();
  Eigen::MatrixXd T(nu, 6);
  for (int k = 0; k < 6; ++k) {
    set_task_rates(state, Vec6::Unit(k));
    T.col(k) = to_eigen(state.getU());
  }
  SimTK::Matrix M;
  matter_.calcM(state, M);
  return T.transpose() * to_eigen(M) * T;
}

}  // namespace stewartlab
