#include "study_output.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "cli_support.hpp"
#include "stewartlab/error.hpp"

namespace stewartlab::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int signal) {
  g_stop.store(true);
  std::signal(signal, SIG_DFL);  // a second one ends the process at once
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

const std::atomic<bool>& install_stop_handler() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return g_stop;
}

StudyReport run_study_with_progress(const LoadedStudy& study, StudyOptions options) {
  for (const std::string& warning : study.spec.warnings)
    std::cerr << "warning: " << warning << "\n";
  const auto start = std::chrono::steady_clock::now();
  options.on_trial = [&](const TrialOutcome& t, int done, int total) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "[" << done << "/" << total << "] trial " << t.id << ":";
    for (std::size_t c = 0; c < t.runs.size(); ++c) {
      std::cerr << " " << study.spec.controllers[c].name << " "
                << run_status_name(t.runs[c].status);
    }
    std::cerr << std::fixed << std::setprecision(1) << "  (" << elapsed << " s elapsed)\n"
              << std::defaultfloat;
  };
  return run_study(study, options);
}

void print_summary(std::ostream& out, const LoadedStudy& study, const StudyReport& report) {
  const StudySpec& spec = study.spec;
  out << "study " << spec.name << ": " << report.outcomes.size() << " trial(s) run now, "
      << report.trials_in_file << " of " << report.trials_total << " in the file\n";
  if (report.outcomes.empty()) return;
  out << "medians over the trials run now (ITSE in m^2 s for X,Y,Z and rad^2 s for angles; "
         "final error: max |e| over the last second, m and rad; force in N)\n";
  out << std::left << std::setw(20) << "controller" << std::setw(10) << "ok/runs";
  for (const char* axis : kTaskAxes) out << std::setw(12) << (std::string("itse ") + axis);
  out << std::setw(14) << "final |e|max" << std::setw(12) << "peak force"
      << "\n";
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    int ok = 0;
    std::vector<std::vector<double>> itse(6);
    std::vector<double> final_error, peak;
    for (const auto& t : report.outcomes) {
      const TrialResult& r = t.runs[c];
      ok += r.status == RunStatus::ok;
      for (int i = 0; i < 6; ++i) itse[i].push_back(r.metrics.itse[i]);
      final_error.push_back(r.metrics.max_abs_error_final.maxCoeff());
      peak.push_back(r.metrics.peak_force.maxCoeff());
    }
    std::ostringstream runs;
    runs << ok << "/" << report.outcomes.size();
    out << std::setw(20) << spec.controllers[c].name << std::setw(10) << runs.str();
    out << std::setprecision(3);
    for (int i = 0; i < 6; ++i) out << std::setw(12) << median(itse[i]);
    out << std::setw(14) << median(final_error) << std::setw(12) << median(peak) << "\n";
  }
  out << std::right;
  for (const auto& t : report.outcomes) {
    for (std::size_t c = 0; c < t.runs.size(); ++c) {
      if (t.runs[c].status != RunStatus::ok) {
        out << "trial " << t.id << ", " << spec.controllers[c].name << ": "
            << run_status_name(t.runs[c].status) << ": " << t.runs[c].message << "\n";
      }
    }
  }
}

void print_paper_comparison(std::ostream& out, const LoadedStudy& study, const StudyReport& report,
                            const std::string& table_path) {
  const StudySpec& spec = study.spec;
  const int tsmc = controller_of_law(spec, "tsmc_prototype");
  const int rn = controller_of_law(spec, "robust_nonlinear");
  const int ctsmc = controller_of_law(spec, "ctsmc");
  // Like the paper: one simulation (a Monte Carlo study's trial 0 is just one random draw).
  if (tsmc < 0 || rn < 0 || ctsmc < 0 || spec.trials != 1 || report.outcomes.empty()) return;
  const auto paper = read_paper_table(table_path);
  const TrialOutcome& t = report.outcomes.front();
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
