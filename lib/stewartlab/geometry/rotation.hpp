#pragma once
// Orientation of the top plate: body-fixed X-Y-Z Euler angles (the MathWorks demo's convention),
// R = Rx(alpha) Ry(beta) Rz(gamma), body to world, and the Euler-rate map Q with
// w_world = Q(alpha, beta) [alpha_dot, beta_dot, gamma_dot]^T. Q is singular at beta = +-pi/2.
#include <cmath>

#include "stewartlab/types.hpp"

namespace stewartlab {

// The sines and cosines of the three angles, computed once for R, Q and Q_dot alike (the task-
// space plant needs all three at every evaluation).
struct EulerTrig {
  double ca = 1.0, sa = 0.0, cb = 1.0, sb = 0.0, cg = 1.0, sg = 0.0;  // all angles zero
  EulerTrig() = default;
  EulerTrig(double alpha, double beta, double gamma)
      : ca(std::cos(alpha)),
        sa(std::sin(alpha)),
        cb(std::cos(beta)),
        sb(std::sin(beta)),
        cg(std::cos(gamma)),
        sg(std::sin(gamma)) {}
};

inline Mat3 rotation(const EulerTrig& t) {
  Mat3 R;
  R << t.cb * t.cg, -t.cb * t.sg, t.sb,                                                  //
      t.ca * t.sg + t.sa * t.sb * t.cg, t.ca * t.cg - t.sa * t.sb * t.sg, -t.sa * t.cb,  //
      t.sa * t.sg - t.ca * t.sb * t.cg, t.sa * t.cg + t.ca * t.sb * t.sg, t.ca * t.cb;
  return R;
}

inline Mat3 rotation(double alpha, double beta, double gamma) {
  return rotation(EulerTrig(alpha, beta, gamma));
}

// Q(alpha, beta): columns are the world directions of the three Euler axes.
inline Mat3 euler_rate_map(const EulerTrig& t) {
  Mat3 Q;
  Q << 1.0, 0.0, t.sb,          //
      0.0, t.ca, -t.sa * t.cb,  //
      0.0, t.sa, t.ca * t.cb;
  return Q;
}

inline Mat3 euler_rate_map(double alpha, double beta) {
  return euler_rate_map(EulerTrig(alpha, beta, 0.0));
}

// dQ/dt along (alpha_dot, beta_dot).
inline Mat3 euler_rate_map_derivative(const EulerTrig& t, double alpha_dot, double beta_dot) {
  Mat3 Qdot;
  Qdot << 0.0, 0.0, t.cb * beta_dot,                                              //
      0.0, -t.sa * alpha_dot, -t.ca * t.cb * alpha_dot + t.sa * t.sb * beta_dot,  //
      0.0, t.ca * alpha_dot, -t.sa * t.cb * alpha_dot - t.ca * t.sb * beta_dot;
  return Qdot;
}

inline Mat3 euler_rate_map_derivative(double alpha, double beta, double alpha_dot,
                                      double beta_dot) {
  return euler_rate_map_derivative(EulerTrig(alpha, beta, 0.0), alpha_dot, beta_dot);
}

// The cross-product matrix: skew(a) b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return S;
}

}  // namespace stewartlab
