#pragma once
// Exceptions stewartlab throws. Messages say what was wrong, where, and what is allowed; the
// command line prints them and exits non-zero.
#include <stdexcept>
#include <string>

namespace stewartlab {

// Bad input from a user: a model or study file, a command-line value.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A pose or set of leg lengths that kinematics cannot serve: outside the stroke, singular,
// forward kinematics not converging.
struct KinematicsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace stewartlab
