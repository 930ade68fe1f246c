#include "stewartlab/sim/metrics.hpp"

#include <cmath>

namespace stewartlab {

void MetricsAccumulator::add(double t, const Vec6& e, const Vec6& e_meas, const Vec6& e_dot_meas,
                             const Vec6& force, const Vec6& s) {
  if (!first_) {
    const double dt = t - previous_t_;
    const Vec6 e2 = e.cwiseAbs2(), pe2 = previous_e_.cwiseAbs2();
    m_.itse += 0.5 * dt * (t * e2 + previous_t_ * pe2);
    m_.iae += 0.5 * dt * (e.cwiseAbs() + previous_e_.cwiseAbs());
    squared_error_integral_ += 0.5 * dt * (e2 + pe2);
    squared_force_integral_ += 0.5 * dt * (force.cwiseAbs2() + previous_force_.cwiseAbs2());
    m_.chattering += (force - previous_force_).cwiseAbs();
  }
  if (first_) m_.s_initial = s.norm();
  for (int i = 0; i < 6; ++i) {
    if (std::abs(e[i]) > spec_.settling_band[i]) last_unsettled_[i] = t;
  }
  m_.peak_force = m_.peak_force.cwiseMax(force.cwiseAbs());
  if (t >= spec_.duration - spec_.final_window - 1e-12) {
    final_window_reached_ = true;
    m_.max_abs_error_final = m_.max_abs_error_final.cwiseMax(e.cwiseAbs());
    // NaN for laws without a sliding surface (their s is NaN), and it stays NaN.
    const double s_norm = s.norm();
    m_.s_bound_final = std::isnan(s_norm) ? s_norm : std::max(m_.s_bound_final, s_norm);
    m_.e_bound_final = m_.e_bound_final.cwiseMax(e_meas.cwiseAbs());
    m_.e_dot_bound_final = m_.e_dot_bound_final.cwiseMax(e_dot_meas.cwiseAbs());
  }
  m_.duration = t;
  previous_t_ = t;
  previous_e_ = e;
  previous_force_ = force;
  first_ = false;
}

void MetricsAccumulator::add_actuation(const Vec6& demanded,
                                       const Eigen::Array<bool, 6, 1>& saturated, double held) {
  m_.peak_demanded_force = m_.peak_demanded_force.cwiseMax(demanded.cwiseAbs());
  m_.saturation_time += held * saturated.cast<double>().matrix();
}

Metrics MetricsAccumulator::finish() const {
  Metrics out = m_;
  const double T = m_.duration > 0.0 ? m_.duration : 1.0;
  out.rms_error = (squared_error_integral_ / T).cwiseSqrt();
  out.rms_force = (squared_force_integral_ / T).cwiseSqrt();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 6; ++i) {
    // Settled only if the band holds at the end of the run; the settling instant is the sample
    // after the last excursion.
    const bool settled = last_unsettled_[i] < m_.duration;
    out.settling_time[i] = !settled ? nan : std::max(last_unsettled_[i], 0.0);
    if (std::isnan(spec_.disturbance_start)) {
      out.recovery_time[i] = nan;
    } else if (!settled) {
      out.recovery_time[i] = nan;
    } else {
      out.recovery_time[i] = std::max(0.0, last_unsettled_[i] - spec_.disturbance_start);
    }
  }
  if (!final_window_reached_) {
    out.max_abs_error_final.setConstant(nan);
    out.s_bound_final = nan;
    out.e_bound_final.setConstant(nan);
    out.e_dot_bound_final.setConstant(nan);
  }
  return out;
}

Metrics MetricsAccumulator::finish_cut_short() const {
  Metrics out = finish();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.max_abs_error_final.setConstant(nan);
  out.s_bound_final = nan;
  out.e_bound_final.setConstant(nan);
  out.e_dot_bound_final.setConstant(nan);
  out.settling_time.setConstant(nan);
  out.recovery_time.setConstant(nan);
  if (!(m_.duration > 0.0)) {
    for (Vec6* v :
         {&out.itse, &out.iae, &out.rms_error, &out.rms_force, &out.peak_force, &out.chattering,
          &out.saturation_time, &out.peak_demanded_force}) {
      v->setConstant(nan);
    }
  }
  return out;
}

}  // namespace stewartlab
