#include "stewartlab/sim/requirement_monitor.hpp"

#include <algorithm>
#include <limits>

namespace stewartlab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Control instants are k / rate: an interval's ends given in the study file (1.0 s) may fall a
// rounding error beside the instant they mean.
constexpr double kTimeSlack = 1e-9;

}  // namespace

RequirementMonitor::RequirementMonitor(const std::vector<RequirementSpec>& specs,
                                       double pulse_end) {
  for (const RequirementSpec& spec : specs) {
    Tracked t{spec, spec.from, spec.to, Vec6::Constant(kInf), {}, Vec6::Constant(kInf)};
    if (spec.form == RequirementForm::eventually_always) {
      t.window_start = pulse_end;
      t.window_end = pulse_end + spec.within;
    }
    tracked_.push_back(std::move(t));
  }
}

void RequirementMonitor::add(double t, const Vec6& e, const Vec6& force,
                             const Vec6& force_command) {
  for (Tracked& r : tracked_) {
    const Vec6& x = r.spec.signal == RequirementSignal::error   ? e
                    : r.spec.signal == RequirementSignal::force ? force
                                                                : force_command;
    // Channels not required stay +inf and never decide a minimum.
    Vec6 room = Vec6::Constant(kInf);
    for (int i : r.spec.channels) room[i] = r.spec.bound[i] - std::abs(x[i]);
    const bool before = t<r.window_start - kTimeSlack, after = t> r.window_end + kTimeSlack;
    if (r.spec.form == RequirementForm::always) {
      if (!before && !after) r.always_min = r.always_min.cwiseMin(room);
    } else if (after) {
      r.after_window_min = r.after_window_min.cwiseMin(room);
    } else if (!before) {
      r.window.push_back(room);
    }
  }
}

std::vector<double> RequirementMonitor::finish(bool completed) const {
  std::vector<double> margins;
  for (const Tracked& r : tracked_) {
    if (!completed) {
      margins.push_back(-kInf);
      continue;
    }
    if (r.spec.form == RequirementForm::always) {
      margins.push_back(r.always_min.minCoeff());
      continue;
    }
    double margin = kInf;
    for (int i : r.spec.channels) {
      // max over t' of the suffix minimum from t' to the run's end, walking t' backwards.
      double suffix = r.after_window_min[i], best = -kInf;
      for (auto k = r.window.rbegin(); k != r.window.rend(); ++k) {
        suffix = std::min(suffix, (*k)[i]);
        best = std::max(best, suffix);
      }
      margin = std::min(margin, best);
    }
    margins.push_back(margin);
  }
  return margins;
}

}  // namespace stewartlab
