#pragma once
// Bounds on the physical values of model and study files: far beyond any Stewart platform, and
// small enough that the terms computed from them (products of masses, inertias, lengths, forces
// and rates) stay finite.
namespace stewartlab {

constexpr double kMaxLength = 1e3;    // m
constexpr double kMaxMass = 1e9;      // kg
constexpr double kMaxInertia = 1e12;  // kg m^2
constexpr double kMaxGravity = 1e3;   // m/s^2
constexpr double kMaxForce = 1e9;     // N
constexpr double kMaxAngleDeg = 360.0;  // degrees (a model's attachment angles)

}  // namespace stewartlab
