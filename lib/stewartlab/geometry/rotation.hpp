#pragma once
// Orientation of the top plate: body-fixed X-Y-Z Euler angles (the MathWorks demo's convention),
// R = Rx(alpha) Ry(beta) Rz(gamma), body to world, and the Euler-rate map Q with
// w_world = Q(alpha, beta) [alpha_dot, beta_dot, gamma_dot]^T. Q is singular at beta = +-pi/2.
#include <cmath>

#include "stewartlab/types.hpp"

namespace stewartlab {

inline Mat3 rotation(double alpha, double beta, double gamma) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  Mat3 R;
  R << cb * cg, -cb * sg, sb,                                    //
      ca * sg + sa * sb * cg, ca * cg - sa * sb * sg, -sa * cb,  //
      sa * sg - ca * sb * cg, sa * cg + ca * sb * sg, ca * cb;
  return R;
}

// Q(alpha, beta): columns are the world directions of the three Euler axes.
inline Mat3 euler_rate_map(double alpha, double beta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  Mat3 Q;
  Q << 1.0, 0.0, sb,      //
      0.0, ca, -sa * cb,  //
      0.0, sa, ca * cb;
  return Q;
}

// dQ/dt along (alpha_dot, beta_dot).
inline Mat3 euler_rate_map_derivative(double alpha, double beta, double alpha_dot,
                                      double beta_dot) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  Mat3 Qdot;
  Qdot << 0.0, 0.0, cb * beta_dot,                                      //
      0.0, -sa * alpha_dot, -ca * cb * alpha_dot + sa * sb * beta_dot,  //
      0.0, ca * alpha_dot, -sa * cb * alpha_dot - ca * sb * beta_dot;
  return Qdot;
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
