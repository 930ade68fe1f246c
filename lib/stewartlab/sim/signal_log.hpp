#pragma once
// The signals of one run, sampled at the log rate. Sized once before the run (no allocation in
// the loop); the names match the datasets of /timeseries/trial_<id>/<controller>/ in results.
#include <vector>

#include "stewartlab/types.hpp"

namespace stewartlab {

struct SignalLog {
  std::vector<double> t;                 // s
  std::vector<Vec6> q;                   // true pose (m, rad)
  std::vector<Vec6> q_des;               // reference pose
  std::vector<Vec6> e;                   // true error q - q_des
  std::vector<Vec6> qdot_meas;           // measured task rates (with noise)
  std::vector<Vec6> force;               // N, actuator forces (held: delayed and limited)
  std::vector<Vec6> force_command;       // N, the controller's command (before delay, limit)
  std::vector<Vec6> s;                   // the law's generalized error
  std::vector<Vec6> leg_length;          // m
  std::vector<Vec6> friction;            // N, friction force on the legs
  std::vector<double> constraint_error;  // m
  std::vector<double> energy;            // J

  void reserve(std::size_t n);
  std::size_t size() const { return t.size(); }
};

}  // namespace stewartlab
