#pragma once
// Fixed-size Eigen types used throughout stewartlab. Task vectors are ordered
// q = [X, Y, Z, alpha, beta, gamma]; leg vectors by leg index 0..5 (legs 1..6).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <array>

namespace stewartlab {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr int kLegCount = 6;
using LegPoints = std::array<Vec3, kLegCount>;

}  // namespace stewartlab
