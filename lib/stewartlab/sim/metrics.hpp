#pragma once
// Per-run metrics, accumulated sample by sample on the control grid (trapezoid rule).
// Errors are true errors e = q - q^d (not measured): the ITSE judges the motion, not the sensor.
#include <limits>

#include "stewartlab/types.hpp"

namespace stewartlab {

struct MetricsSpec {
  double duration = 5.0;  // s, T
  // |e_i| <= band_i counts as settled (m for X, Y, Z; rad for angles).
  Vec6 settling_band = (Vec6() << 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3).finished();
  double disturbance_start = std::numeric_limits<double>::quiet_NaN();  // s, NaN if none
  double final_window = 1.0;  // s: "final" metrics over [T - window, T]
};

struct Metrics {
  Vec6 itse = Vec6::Zero();                 // int t e^2 dt: m^2 s, rad^2 s
  Vec6 iae = Vec6::Zero();                  // int |e| dt: m s, rad s
  Vec6 rms_error = Vec6::Zero();            // m, rad
  Vec6 max_abs_error_final = Vec6::Zero();  // m, rad, over the final window
  Vec6 settling_time = Vec6::Zero();        // s: from then on |e_i| <= band_i (NaN: never)
  Vec6 recovery_time = Vec6::Zero();        // s after the disturbance starts (NaN: never)
  Vec6 rms_force = Vec6::Zero();            // N, per leg
  Vec6 peak_force = Vec6::Zero();           // N, per leg, max |f|
  Vec6 chattering = Vec6::Zero();           // N, total variation sum |f_k - f_k-1| per leg
  // The actuators (plant/actuator_stage.hpp): the forces above are the delivered ones.
  Vec6 saturation_time = Vec6::Zero();      // s per leg, held at a force limit
  Vec6 peak_demanded_force = Vec6::Zero();  // N per leg, max |command| (before delay and limit)
  // Theorem 1 diagnostics, measured over the final window (measured errors e', as the theorem).
  double s_initial = 0.0;                 // ||s(0)||, for the settling-time estimate
  double s_bound_final = 0.0;             // max ||s||
  Vec6 e_bound_final = Vec6::Zero();      // max |e'_i|
  Vec6 e_dot_bound_final = Vec6::Zero();  // max |e_dot'_i|
  double duration = 0.0;                  // s actually simulated
};

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const MetricsSpec& spec) : spec_(spec) {}

  // One control-grid sample: time, true error, measured error and rate error, the delivered
  // force, s.
  void add(double t, const Vec6& e, const Vec6& e_meas, const Vec6& e_dot_meas, const Vec6& force,
           const Vec6& s);

  // The actuators at the same sample: the controller's command (demanded force), and which legs'
  // delivered forces are clipped at a limit for the `held` seconds to come (0 at the last sample).
  void add_actuation(const Vec6& demanded, const Eigen::Array<bool, 6, 1>& saturated, double held);

  // The metrics of a run that ended as planned. Final-window values are NaN if no sample fell
  // into the window.
  Metrics finish() const;
  // The metrics of a run cut short by a fault: the integrals, rms values, peak force and
  // chattering up to the failure (Metrics::duration, NaN if it failed before the first control
  // period ended); the final-window, settling and recovery values, which need the whole run,
  // NaN.
  Metrics finish_cut_short() const;

 private:
  MetricsSpec spec_;
  Metrics m_;
  Vec6 squared_error_integral_ = Vec6::Zero();
  Vec6 squared_force_integral_ = Vec6::Zero();
  Vec6 last_unsettled_ = Vec6::Constant(-1.0);  // last time |e| > band (-1: none)
  double previous_t_ = 0.0;
  Vec6 previous_e_ = Vec6::Zero(), previous_force_ = Vec6::Zero();
  bool first_ = true;
  bool final_window_reached_ = false;
};

}  // namespace stewartlab
