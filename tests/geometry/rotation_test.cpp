// Rotation R, the Euler-rate map Q and its derivative, against independent constructions:
// Eigen's AngleAxis products and finite differences of R.
#include "stewartlab/geometry/rotation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace stewartlab {
namespace {

Mat3 rotation_from_axes(double a, double b, double g) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(a, Vec3::UnitX()) * AngleAxisd(b, Vec3::UnitY()) *
          AngleAxisd(g, Vec3::UnitZ()))
      .toRotationMatrix();
}

Vec3 unskew(const Mat3& S) { return Vec3(S(2, 1), S(0, 2), S(1, 0)); }

TEST(Rotation, IsRxRyRzProduct) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 100; ++n) {
    const double a = u(rng), b = u(rng), g = u(rng);
    EXPECT_LT((rotation(a, b, g) - rotation_from_axes(a, b, g)).norm(), 1e-14);
  }
}

TEST(EulerRateMap, GivesWorldAngularVelocityFromRdotRt) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  const double h = 1e-6;
  for (int n = 0; n < 100; ++n) {
    const Vec3 theta(u(rng), u(rng), u(rng));
    const Vec3 rate(u(rng), u(rng), u(rng));
    auto R = [&](double t) {
      const Vec3 th = theta + t * rate;
      return rotation_from_axes(th[0], th[1], th[2]);
    };
    const Mat3 R_dot = (R(h) - R(-h)) / (2 * h);
    const Vec3 w = unskew(R_dot * R(0).transpose());
    EXPECT_LT((euler_rate_map(theta[0], theta[1]) * rate - w).norm(), 1e-8);
  }
}

TEST(EulerRateMap, DerivativeMatchesFiniteDifference) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  const double h = 1e-6;
  for (int n = 0; n < 100; ++n) {
    const double a = u(rng), b = u(rng), ad = u(rng), bd = u(rng);
    const Mat3 fd =
        (euler_rate_map(a + h * ad, b + h * bd) - euler_rate_map(a - h * ad, b - h * bd)) / (2 * h);
    EXPECT_LT((euler_rate_map_derivative(a, b, ad, bd) - fd).norm(), 1e-8);
  }
}

TEST(Skew, IsCrossProduct) {
  const Vec3 a(1.0, -2.0, 3.0), b(0.5, 4.0, -1.0);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}

}  // namespace
}  // namespace stewartlab
