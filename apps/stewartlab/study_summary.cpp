#include "study_summary.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>

#include "cli_support.hpp"
#include "crosscheck_output.hpp"
#include "stewartlab/sim/run_status.hpp"

namespace stewartlab::cli {
namespace {

constexpr std::int8_t kOk = static_cast<std::int8_t>(RunStatus::ok);

// "k/n as a percentage (its exact 95 % interval)": Clopper-Pearson, from Boost.Math's binomial
// bounds: it covers at least 95 % for any n. "-" for no run.
std::string rate_text(std::int64_t count, std::int64_t runs) {
  if (runs == 0) return "-";
  using Binomial = boost::math::binomial_distribution<double>;
  const auto n = static_cast<double>(runs), k = static_cast<double>(count);
  const double alpha = 0.05;
  const double low = Binomial::find_lower_bound_on_p(n, k, alpha / 2);
  const double high = Binomial::find_upper_bound_on_p(n, k, alpha / 2);
  std::ostringstream text;
  text << std::fixed << std::setprecision(k == 0 || k == n ? 0 : 1) << 100.0 * k / n << " ("
       << std::setprecision(1) << 100.0 * low << "-" << 100.0 * high << ")";
  return text.str();
}

// A median in three significant digits (printf's %.3g), "-" when there is none.
std::string median_text(const std::vector<double>& values) {
  const double m = median(values);
  if (std::isnan(m)) return "-";
  std::ostringstream text;
  text << std::setprecision(3) << m;
  return text.str();
}

// The values of the ok runs.
std::vector<double> of_ok_runs(const std::vector<double>& values,
                               const std::vector<std::int8_t>& status) {
  std::vector<double> ok;
  for (std::size_t k = 0; k < status.size(); ++k) {
    if (status[k] == kOk) ok.push_back(values[k]);
  }
  return ok;
}

void print_header(std::ostream& out, const std::string& path, const ResultsSummary& s) {
  out << path << ": study \"" << s.study << "\", format version " << s.format_version
      << ", stewartlab " << s.stewartlab_version << " (revision " << s.git_revision << "), created "
      << s.created_utc << ", seed " << s.seed << "\n";
  out << "trials: " << s.trial_ids.size() << " of " << s.trials_planned
      << (s.complete ? " (complete)" : " (incomplete: stopped or still running)")
      << "; signals kept for " << s.timeseries_trials << " trial(s)";
  if (s.shard.count > 0) {
    out << "; shard " << s.shard.index << " of " << s.shard.count << " (the trials with id % "
        << s.shard.count << " == " << s.shard.index - 1 << ")";
  }
  out << "\n";
  if (!s.attributes_checksummed) {
    out << "attributes: not checksummed (a file from before attribute checksums: its datasets "
           "were verified, its attributes could not be)\n";
  }
}

void print_controller_table(std::ostream& out, const ResultsSummary& s) {
  out << std::defaultfloat << std::setprecision(3)
      << "medians over the ok runs ('-': none): ITSE in m^2 s (X, Y, Z) and rad^2 s (alpha, "
         "beta, gamma); final |e|max: max |e| over the last "
      << s.final_window
      << " s and the axes (m, rad); peak force: max over the legs (N); wall s: per run (all "
         "runs); failed %: with its exact (Clopper-Pearson) 95 % interval\n";
  // Wide enough for sweep variants' names (parsers/study_sweep.hpp), which list their values.
  std::size_t name_width = 20, law_width = 6;
  for (const auto& c : s.controllers) {
    name_width = std::max(name_width, c.name.size() + 2);
    law_width = std::max(law_width, c.law.size() + 2);
  }
  const std::size_t runs_width =
      std::max<std::size_t>(9, 2 * std::to_string(s.trial_ids.size()).size() + 3);
  out << std::left << std::setw(name_width) << "controller" << std::setw(law_width) << "law"
      << std::setw(runs_width) << "ok/runs" << std::setw(19) << "failed % (95% CI)";
  for (const char* axis : kTaskAxes) out << std::setw(11) << (std::string("itse ") + axis);
  out << std::setw(14) << "final |e|max" << std::setw(12) << "peak force" << std::setw(9)
      << "wall s"
      << "failed runs\n";
  for (const auto& c : s.controllers) {
    std::map<std::int8_t, std::int64_t> failed;  // by status, in the enumeration's order
    for (std::int8_t status : c.status) {
      if (status != kOk) ++failed[status];
    }
    const auto runs = static_cast<std::int64_t>(c.status.size());
    std::int64_t failures = 0;
    std::ostringstream by_status;
    for (const auto& [status, n] : failed) {
      by_status << (failures > 0 ? ", " : "") << n << " "
                << run_status_name(static_cast<RunStatus>(status));
      failures += n;
    }
    out << std::setw(name_width) << c.name << std::setw(law_width) << c.law << std::setw(runs_width)
        << (std::to_string(runs - failures) + "/" + std::to_string(runs)) << std::setw(19)
        << rate_text(failures, runs);
    for (int i = 0; i < 6; ++i) {
      std::vector<double> axis;
      for (const Vec6& v : c.itse) axis.push_back(v[i]);
      out << std::setw(11) << median_text(of_ok_runs(axis, c.status));
    }
    out << std::setw(14) << median_text(of_ok_runs(c.final_error, c.status)) << std::setw(12)
        << median_text(of_ok_runs(c.peak_force, c.status)) << std::setw(9)
        << median_text(c.wall_time) << (failures == 0 ? "none" : by_status.str()) << "\n";
  }
  out << std::right;
}

// Per controller and requirement: how many runs met it, the pass rate with its exact interval,
// the worst (smallest) margin and the first trial that gave it.
void print_requirement_table(std::ostream& out, const ResultsSummary& s) {
  out << "\nrequirements: runs that met each (margin >= 0; a run cut short meets none), the "
         "pass rate in % with its exact (Clopper-Pearson) 95 % interval, the worst margin "
         "(distance from violation, negative: violated) and its trial\n";
  std::size_t name_width = 20, requirement_width = 13;
  for (const auto& c : s.controllers) name_width = std::max(name_width, c.name.size() + 2);
  for (const auto& r : s.requirements) {
    requirement_width = std::max(requirement_width, r.name.size() + 2);
  }
  out << std::left << std::setw(name_width) << "controller" << std::setw(requirement_width)
      << "requirement" << std::setw(11) << "pass/runs" << std::setw(19) << "pass % (95% CI)"
      << std::setw(14) << "worst margin" << std::setw(7) << "units"
      << "worst trial\n";
  for (const auto& c : s.controllers) {
    for (std::size_t q = 0; q < s.requirements.size(); ++q) {
      std::int64_t passed = 0;
      std::size_t worst = 0;
      for (std::size_t k = 0; k < c.requirement_margin.size(); ++k) {
        const double margin = c.requirement_margin[k][q];
        if (margin >= 0.0) ++passed;
        if (margin < c.requirement_margin[worst][q]) worst = k;
      }
      const auto runs = static_cast<std::int64_t>(c.requirement_margin.size());
      std::ostringstream margin;
      margin << std::setprecision(3) << c.requirement_margin[worst][q];
      out << std::setw(name_width) << c.name << std::setw(requirement_width)
          << s.requirements[q].name << std::setw(11)
          << (std::to_string(passed) + "/" + std::to_string(runs)) << std::setw(19)
          << rate_text(passed, runs) << std::setw(14) << margin.str() << std::setw(7)
          << s.requirements[q].units << s.trial_ids[worst] << "\n";
    }
  }
  out << std::right;
}

// Why runs failed: the first ResultsSummary::kFailuresRead of them, in trial order.
void print_first_failures(std::ostream& out, const ResultsSummary& s) {
  std::vector<std::tuple<std::size_t, std::size_t, const ResultsSummary::FailedRun*>> first;
  std::int64_t failures = 0;
  for (std::size_t c = 0; c < s.controllers.size(); ++c) {
    const auto& controller = s.controllers[c];
    failures += std::count_if(controller.status.begin(), controller.status.end(),
                              [](std::int8_t status) { return status != kOk; });
    for (const auto& f : controller.first_failures) first.emplace_back(f.row, c, &f);
  }
  std::sort(first.begin(), first.end());
  first.resize(std::min(first.size(), ResultsSummary::kFailuresRead));
  for (const auto& [row, c, f] : first) {
    out << "trial " << s.trial_ids[row] << ", " << s.controllers[c].name << ": "
        << run_status_name(static_cast<RunStatus>(s.controllers[c].status[row])) << ": "
        << f->message << "\n";
  }
  const auto unlisted = failures - static_cast<std::int64_t>(first.size());
  if (unlisted > 0) out << "(and " << unlisted << " more failed runs)\n";
}

// The study's controller of a given law, if it has exactly one.
int controller_of_law(const ResultsSummary& s, const char* law) {
  int found = -1;
  for (std::size_t c = 0; c < s.controllers.size(); ++c) {
    if (s.controllers[c].law == law) {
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

void print_paper_comparison(std::ostream& out, const ResultsSummary& s,
                            const std::string& table_path) {
  const int tsmc = controller_of_law(s, "tsmc_prototype");
  const int rn = controller_of_law(s, "robust_nonlinear");
  const int ctsmc = controller_of_law(s, "ctsmc");
  // Like the paper: one simulation (a Monte Carlo study's trial 0, or one replayed trial of it,
  // is just one random draw).
  if (tsmc < 0 || rn < 0 || ctsmc < 0 || s.study_trials != 1 || s.trial_ids.size() != 1) return;
  for (int c : {tsmc, rn, ctsmc}) {
    if (s.controllers[c].status[0] != kOk) {
      out << "\nno comparison with the paper's Table 1: " << s.controllers[c].name << " "
          << run_status_name(static_cast<RunStatus>(s.controllers[c].status[0]))
          << " (a failed run has no ITSE over the run)\n";
      return;
    }
  }
  const auto paper = read_paper_table(table_path);
  out << "\nITSE over the run, trial " << s.trial_ids[0]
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
    const double a = s.controllers[tsmc].itse[0][i], b = s.controllers[rn].itse[0][i],
                 c = s.controllers[ctsmc].itse[0][i];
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

}  // namespace

void print_results_summary(std::ostream& out, const std::string& path, const ResultsSummary& s,
                           const std::string& table_path) {
  print_header(out, path, s);
  out << "\n";
  if (s.trial_ids.empty()) {
    out << "no finished trial in the file yet\n";
    return;
  }
  print_controller_table(out, s);
  print_first_failures(out, s);
  if (!s.requirements.empty()) print_requirement_table(out, s);
  CrosscheckTally tally;
  for (const auto& c : s.controllers) {
    for (std::size_t k = 0; k < c.crosscheck_pose_error.size(); ++k) {
      tally.add(c.crosscheck_pose_error[k], c.crosscheck_force_error[k], s.crosscheck_tolerance);
    }
  }
  print_crosscheck(out, tally, s.crosscheck_tolerance);
  print_paper_comparison(out, s, table_path);
}

}  // namespace stewartlab::cli
