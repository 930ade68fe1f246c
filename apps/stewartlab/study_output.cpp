#include "study_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <boost/math/distributions/binomial.hpp>

#include "cli_support.hpp"
#include "crosscheck_output.hpp"
#include "progress_display.hpp"
#include "stewartlab/error.hpp"

namespace stewartlab::cli {
namespace {

std::atomic<bool> g_stop{false}, g_abort{false};

// Failed runs listed on stderr one by one while a study runs; the rest are counted.
constexpr std::int64_t kFailuresListedLive = 20;

// The first signal stops, the second aborts the running trials, a third ends the process.
extern "C" void on_stop_signal(int signal) {
  if (!g_stop.exchange(true)) return;
  g_abort.store(true);
  std::signal(signal, SIG_DFL);
}

// The study's controller of a given law, if it has exactly one.
int controller_of_law(const StudySpec& spec, const char* law) {
  int found = -1;
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    if (spec.controllers[c].law == law) {
      if (found >= 0) return -1;
      found = static_cast<int>(c);
    }
  }
  return found;
}

// data/paper-table1.csv: a comment line, a header "axis,tsmc_prototype,robust_nonlinear,ctsmc",
// then one line per axis.
std::map<std::string, std::vector<double>> read_paper_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the paper's table " + path);
  std::map<std::string, std::vector<double>> table;
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    std::stringstream fields(line);
    std::string axis, value;
    std::getline(fields, axis, ',');
    std::vector<double> row;
    while (std::getline(fields, value, ',')) row.push_back(std::stod(value));
    table[axis] = row;
  }
  return table;
}

}  // namespace

void install_stop_handler(StudyOptions& options) {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  options.stop = &g_stop;
  options.abort = &g_abort;
}

namespace {

// A running study's progress on stderr: lines of their own (warnings, a stop, failed runs),
// above the bar when there is one.
class ProgressReporter final : public StudyObserver {
 public:
  ProgressReporter(const LoadedStudy& study, ProgressStyle style, double stop_wait)
      : study_(study), style_(style), stop_wait_(stop_wait) {
    if (style == ProgressStyle::automatic) {
      display_ = std::make_unique<ProgressDisplay>(std::cerr, isatty(STDERR_FILENO) == 1);
    }
  }

  void say(const std::string& text) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (display_) {
        display_->say(line);
      } else {
        std::cerr << line << "\n";
      }
    }
  }

  // Ends the bar's line (before the summary or an error message).
  void finish() {
    if (display_) display_->finish();
  }

  void stopping(const std::vector<std::int64_t>& running) override {
    std::ostringstream msg;
    msg << "stopping: waiting at most " << stop_wait_ << " s for " << running.size()
        << " running trial(s)";
    if (!running.empty()) {
      msg << " (" << running.front();
      if (running.size() > 1) msg << ".." << running.back();
      msg << ")";
    }
    msg << " to finish; a second signal abandons them at once (finished trials stay in the "
           "file)";
    say(msg.str());
  }

  void thread_shortage(int created, int wanted, const std::string& why) override {
    say("warning: only " + std::to_string(created) + " of " + std::to_string(wanted) +
        " worker threads could be started (" + why + "); running with " +
        std::to_string(created));
  }

  void repaired(const std::string& how) override { say("repaired: " + how); }

  void run_done(const TrialResult& run, std::int64_t done, std::int64_t total) override {
    if (display_) display_->run_done(run.status != RunStatus::ok, done, total);
  }

  void trial_written(const TrialOutcome& t, std::int64_t done, std::int64_t total) override {
    if (style_ == ProgressStyle::trial_lines) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      std::cerr << "[" << done << "/" << total << "] trial " << t.id << ":";
      for (std::size_t c = 0; c < t.runs.size(); ++c) {
        std::cerr << " " << study_.spec.controllers[c].name << " "
                  << run_status_name(t.runs[c].status);
      }
      std::cerr << std::fixed << std::setprecision(1) << "  (" << elapsed << " s elapsed)\n"
                << std::defaultfloat;
    } else if (display_) {
      for (std::size_t c = 0; c < t.runs.size(); ++c) {
        if (t.runs[c].status == RunStatus::ok) continue;
        if (++failures_listed_ > kFailuresListedLive) continue;
        say("failed: trial " + std::to_string(t.id) + ", " + study_.spec.controllers[c].name +
            ": " + run_status_name(t.runs[c].status) + ": " + t.runs[c].message);
        if (failures_listed_ == kFailuresListedLive) {
          say("(further failed runs are counted in the progress line; the summary lists the "
              "first ten)");
        }
      }
    }
    std::ostringstream warnings;
    warn_crosscheck(warnings, study_.spec, t);
    say(warnings.str());
  }

 private:
  const LoadedStudy& study_;
  const ProgressStyle style_;
  const double stop_wait_;
  std::unique_ptr<ProgressDisplay> display_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::int64_t failures_listed_ = 0;
};

}  // namespace

StudyReport run_study_with_progress(const LoadedStudy& study, StudyOptions options,
                                    ProgressStyle style) {
  for (const std::string& warning : study.spec.warnings)
    std::cerr << "warning: " << warning << "\n";
  ProgressReporter reporter(study, style, options.stop_wait);
  options.observer = &reporter;
  try {
    StudyReport report = run_study(study, options);
    reporter.finish();
    return report;
  } catch (...) {
    reporter.finish();  // ends the bar's line before the error message
    throw;
  }
}

namespace {

// "k/n as a percentage (its exact 95 % interval)": Clopper-Pearson, from Boost.Math's binomial
// bounds: it covers at least 95 % for any n, a little wider than the report's Wilson interval.
std::string failure_rate_text(std::int64_t failures, std::int64_t runs) {
  using Binomial = boost::math::binomial_distribution<double>;
  const auto n = static_cast<double>(runs), k = static_cast<double>(failures);
  const double alpha = 0.05;
  const double low = Binomial::find_lower_bound_on_p(n, k, alpha / 2);
  const double high = Binomial::find_upper_bound_on_p(n, k, alpha / 2);
  std::ostringstream text;
  text << std::fixed << std::setprecision(k == 0 || k == n ? 0 : 1) << 100.0 * k / n << " ("
       << std::setprecision(1) << 100.0 * low << "-" << 100.0 * high << ")";
  return text.str();
}

}  // namespace

void print_summary(std::ostream& out, const LoadedStudy& study, const StudyReport& report) {
  const StudySpec& spec = study.spec;
  out << "study " << spec.name << ": " << report.outcomes.size() << " trial(s) run now, "
      << report.trials_in_file << " of " << report.trials_total << " in the file\n";
  if (report.outcomes.empty()) return;
  out << "medians over the ok runs of the trials run now (ITSE in m^2 s for X,Y,Z and rad^2 s "
         "for angles; final error: max |e| over the last "
      << spec.trial.metrics.final_window << " s, m and rad; force in N); '-': no ok run\n";
  // Wide enough for sweep variants' names (parsers/study_sweep.hpp), which list their values.
  int name_width = 20;
  for (const ControllerSpec& c : spec.controllers) {
    name_width = std::max(name_width, static_cast<int>(c.name.size()) + 2);
  }
  out << std::left << std::setw(name_width) << "controller" << std::setw(10) << "ok/runs";
  for (const char* axis : kTaskAxes) out << std::setw(12) << (std::string("itse ") + axis);
  out << std::setw(14) << "final |e|max" << std::setw(12) << "peak force" << std::setw(19)
      << "failed % (95% CI)"
      << "failed runs\n";
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    std::map<RunStatus, std::int64_t> failed;
    std::vector<std::vector<double>> itse(6);
    std::vector<double> final_error, peak;
    for (const auto& t : report.outcomes) {
      const TrialResult& r = t.runs[c];
      if (r.status != RunStatus::ok) {
        ++failed[r.status];
        continue;
      }
      for (int i = 0; i < 6; ++i) itse[i].push_back(r.metrics.itse[i]);
      final_error.push_back(r.metrics.max_abs_error_final.maxCoeff());
      peak.push_back(r.metrics.peak_force.maxCoeff());
    }
    std::ostringstream runs, failures;
    runs << final_error.size() << "/" << report.outcomes.size();
    for (const auto& [status, n] : failed) {
      failures << (failures.tellp() > 0 ? ", " : "") << n << " " << run_status_name(status);
    }
    auto cell = [&](int width, const std::vector<double>& values) {
      std::ostringstream text;
      if (values.empty()) {
        text << "-";
      } else {
        text << std::setprecision(3) << median(values);
      }
      out << std::setw(width) << text.str();
    };
    out << std::setw(name_width) << spec.controllers[c].name << std::setw(10) << runs.str();
    for (int i = 0; i < 6; ++i) cell(12, itse[i]);
    cell(14, final_error);
    cell(12, peak);
    const auto runs_done = static_cast<std::int64_t>(report.outcomes.size());
    out << std::setw(19) << failure_rate_text(runs_done - static_cast<std::int64_t>(final_error.size()),
                                              runs_done)
        << (failed.empty() ? "none" : failures.str()) << "\n";
  }
  out << std::right;
  // Why runs failed, the first few of them.
  constexpr std::size_t kFailuresListed = 10;
  std::size_t listed = 0, unlisted = 0;
  for (const auto& t : report.outcomes) {
    for (std::size_t c = 0; c < t.runs.size(); ++c) {
      if (t.runs[c].status == RunStatus::ok) continue;
      if (listed == kFailuresListed) {
        ++unlisted;
        continue;
      }
      ++listed;
      out << "trial " << t.id << ", " << spec.controllers[c].name << ": "
          << run_status_name(t.runs[c].status) << ": " << t.runs[c].message << "\n";
    }
  }
  if (unlisted > 0) out << "(and " << unlisted << " more failed runs)\n";
  print_crosscheck(out, tally_crosscheck(spec, report), spec.crosscheck.tolerance);
}

void print_paper_comparison(std::ostream& out, const LoadedStudy& study, const StudyReport& report,
                            const std::string& table_path) {
  const StudySpec& spec = study.spec;
  const int tsmc = controller_of_law(spec, "tsmc_prototype");
  const int rn = controller_of_law(spec, "robust_nonlinear");
  const int ctsmc = controller_of_law(spec, "ctsmc");
  // Like the paper: one simulation (a Monte Carlo study's trial 0 is just one random draw).
  if (tsmc < 0 || rn < 0 || ctsmc < 0 || spec.trials != 1 || report.outcomes.empty()) return;
  const TrialOutcome& t = report.outcomes.front();
  for (int c : {tsmc, rn, ctsmc}) {
    if (t.runs[c].status != RunStatus::ok) {
      out << "\nno comparison with the paper's Table 1: " << spec.controllers[c].name << " "
          << run_status_name(t.runs[c].status) << " (a failed run has no ITSE over the run)\n";
      return;
    }
  }
  const auto paper = read_paper_table(table_path);
  out << "\nITSE over 0.." << spec.trial.duration << " s, trial " << t.id
      << ", beside the paper's Table 1 (m^2 s for X, Y, Z; rad^2 s for alpha, beta, gamma)\n";
  out << std::setw(6) << "axis"
      << " |" << std::setw(11) << "TSMC" << std::setw(11) << "RN" << std::setw(11) << "CTSMC"
      << " |" << std::setw(9) << "paper" << std::setw(9) << "paper" << std::setw(9) << "paper"
      << " |" << std::setw(15) << "RN/TSMC" << std::setw(15) << "CTSMC/TSMC"
      << "\n";
  out << std::setw(6) << ""
      << " |" << std::setw(33) << "stewartlab"
      << " |" << std::setw(9) << "TSMC" << std::setw(9) << "RN" << std::setw(9) << "CTSMC"
      << " |" << std::setw(15) << "here (paper)" << std::setw(15) << "here (paper)"
      << "\n";
  for (int i = 0; i < 6; ++i) {
    const double a = t.runs[tsmc].metrics.itse[i], b = t.runs[rn].metrics.itse[i],
                 c = t.runs[ctsmc].metrics.itse[i];
    const auto row =
        paper.count(kTaskAxes[i]) ? paper.at(kTaskAxes[i]) : std::vector<double>(3, NAN);
    std::ostringstream r1, r2;
    r1 << std::fixed << std::setprecision(1) << b / a << " (" << row[1] / row[0] << ")";
    r2 << std::fixed << std::setprecision(1) << c / a << " (" << row[2] / row[0] << ")";
    out << std::setw(6) << kTaskAxes[i] << " |" << std::scientific << std::setprecision(3)
        << std::setw(11) << a << std::setw(11) << b << std::setw(11) << c << " |" << std::fixed
        << std::setprecision(4) << std::setw(9) << row[0] << std::setw(9) << row[1] << std::setw(9)
        << row[2] << " |" << std::setw(15) << r1.str() << std::setw(15) << r2.str() << "\n"
        << std::defaultfloat;
  }
}

int finish_study(const StudyReport& report, const std::string& out_path) {
  if (report.interrupted) {
    std::cerr << "stopped: " << report.trials_in_file << " of " << report.trials_total
              << " trials are in " << out_path << "; run again with --resume to add the rest\n";
    return 130;
  }
  std::cerr << "wrote " << out_path << " (" << report.trials_in_file << " trials, complete)\n";
  return kExitOk;
}

}  // namespace stewartlab::cli
