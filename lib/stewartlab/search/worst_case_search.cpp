#include "worst_case_search.hpp"

#include <algorithm>
#include <iomanip>
#include <iterator>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <toml++/toml.h>

#include "stewartlab/error.hpp"
#include "stewartlab/results/results_file.hpp"
#include "stewartlab/runner/study_runner.hpp"
#include "stewartlab/runner/worker_threads.hpp"
#include "stewartlab/study/sampling_design.hpp"
#include "stewartlab/study/trial_sampler.hpp"
#include "stewartlab/study/uncertainty_spec.hpp"

namespace stewartlab {
namespace {

// Runs each trial's one controller through `executor`, a slot per thread (at most one per trial).
void run_batch(std::vector<TrialOutcome>& trials, const RunExecutor& executor) {
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto work = [&](int slot) {
    for (std::size_t k; (k = next++) < trials.size();) {
      try {
        trials[k].runs[0] = executor.run(slot, trials[k], 0, nullptr);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  const int slots = std::min<int>(std::max(executor.slots, 1), static_cast<int>(trials.size()));
  for (int slot = 1; slot < slots; ++slot) threads.emplace_back(work, slot);
  work(0);
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

// run_controller on this process's threads (0: worker_threads' choice).
RunExecutor local_executor(const LoadedStudy& study, const StudyContext& context, int threads) {
  const int wanted =
      worker_threads(study.spec, threads, static_cast<int>(std::thread::hardware_concurrency()));
  return RunExecutor{wanted,
                     [&study, &context](int, const TrialOutcome& trial, std::size_t c,
                                        const std::atomic<bool>* abandon) {
                       return run_controller(study, context, trial, c, abandon);
                     }};
}

// Trial `id` of the search at `point`, on noise seed `seed`: one controller, not yet run.
TrialOutcome search_trial(const StudySpec& spec, const SearchBox& box, std::int64_t id,
                          std::uint64_t seed, const std::vector<double>& point) {
  TrialOutcome t;
  t.id = id;
  t.seed = seed;
  t.params = box.params(spec.uncertainty, point);
  t.keep_timeseries = spec.timeseries < 0 || id < spec.timeseries;
  t.runs.resize(1);
  return t;
}

// The objective's value of a run; NaN for one cut short (its metrics stop part way).
double value_or_nan(const SearchObjective& objective, const RunResult& run) {
  return run.status == RunStatus::ok ? objective_value(objective, run)
                                     : std::numeric_limits<double>::quiet_NaN();
}

SearchRerun rerun_record(const SearchObjective& objective, const RunResult& run) {
  return {value_or_nan(objective, run), run.status, run.requirement_margins};
}

// Runs candidates as the file's next trials and keeps what they gave; those the file already
// holds (a resume's) are taken as recorded.
class Evaluator {
 public:
  Evaluator(const LoadedStudy& study, const SearchOptions& options, const SearchBox& box,
            ResultsFile& file)
      : study_(study),
        options_(options),
        box_(box),
        file_(file),
        context_(study_context(study)),
        executor_(options.executor ? *options.executor
                                   : local_executor(study, context_, options.threads)),
        seed_(trial_seed(study.spec.seed, 0)),
        recorded_(file.recorded_trials()) {}

  std::int64_t spent() const { return static_cast<std::int64_t>(evaluations_.size()); }
  const std::vector<std::int64_t>& batches() const { return batches_; }
  std::int64_t left() const { return options_.budget - spent(); }
  const std::vector<SearchEvaluation>& evaluations() const { return evaluations_; }

  // The badness of each point, run on all threads as trials spent(), spent() + 1, ...
  std::vector<double> evaluate(const std::vector<std::vector<double>>& points) {
    const StudySpec& spec = study_.spec;
    std::vector<TrialOutcome> trials;
    for (std::size_t k = 0; k < points.size(); ++k) {
      // Common random numbers: trial 0's noise for every candidate.
      trials.push_back(
          search_trial(spec, box_, spent() + static_cast<std::int64_t>(k), seed_, points[k]));
    }
    // The file's trials are ids 0, 1, ...: those of this batch it holds come first.
    const auto first = static_cast<std::size_t>(spent());
    const std::size_t held =
        std::min(trials.size(), recorded_.size() > first ? recorded_.size() - first : 0);
    for (std::size_t k = 0; k < held; ++k) trials[k].runs[0] = recorded_run(trials[k]);
    std::vector<TrialOutcome> fresh(std::make_move_iterator(trials.begin() + held),
                                    std::make_move_iterator(trials.end()));
    run_batch(fresh, executor_);
    std::move(fresh.begin(), fresh.end(), trials.begin() + held);
    batches_.push_back(static_cast<std::int64_t>(trials.size()));

    std::vector<double> badness;
    for (std::size_t k = 0; k < trials.size(); ++k) {
      const TrialOutcome& t = trials[k];
      if (k >= held) file_.append(trial_record(spec, t));
      const RunResult& run = t.runs[0].result;
      SearchEvaluation e;
      e.trial = t.id;
      e.point = points[k];
      e.values = box_.values(t.params);
      e.status = run.status;
      e.value = value_or_nan(options_.objective, run);
      e.badness = stewartlab::badness(options_.objective, run);
      e.margins = run.requirement_margins;
      evaluations_.push_back(std::move(e));
      badness.push_back(evaluations_.back().badness);
    }
    return badness;
  }

  // The evaluation run again on trials 0..count-1's noise seeds (not written, no signals
  // kept): the spread the noise gives; on seed 0 it is the evaluation itself.
  std::vector<SearchRerun> noise_reruns(const SearchEvaluation& e, std::int64_t count) {
    std::vector<TrialOutcome> trials;
    for (std::int64_t id = 0; id < count; ++id) {
      trials.push_back(
          search_trial(study_.spec, box_, e.trial, trial_seed(study_.spec.seed, id), e.point));
      trials.back().keep_timeseries = false;
    }
    run_batch(trials, executor_);
    std::vector<SearchRerun> reruns;
    for (const TrialOutcome& t : trials) {
      reruns.push_back(rerun_record(options_.objective, t.runs[0].result));
    }
    return reruns;
  }

 private:
  // The file's run of trial t, once its draws are t's: else the file is another search's (the
  // same configuration, other candidates: an edited file, or another version's swarm).
  ControllerRun recorded_run(const TrialOutcome& t) const {
    const RecordedTrial& r = recorded_.at(static_cast<std::size_t>(t.id));
    if (r.params != t.params.recorded) {
      std::size_t k = 0;
      while (k + 1 < r.params.size() && r.params[k] == t.params.recorded[k]) ++k;
      std::ostringstream msg;
      msg << std::setprecision(17) << options_.out << ": trial " << t.id << " holds "
          << recorded_parameters(study_.spec.uncertainty).at(k).name << " = " << r.params[k]
          << " where this search's trial " << t.id << " draws " << t.params.recorded[k]
          << ": the file was written by another search; " << flag_text(options_.spelling, "resume")
          << " continues only the search that wrote it (write this one to another "
          << option_text(options_.spelling, "out") << ")";
      throw InputError(msg.str());
    }
    const RecordedRun& run = r.runs.front();
    return {run.result, run.bounds, run.crosscheck};
  }

  const LoadedStudy& study_;
  const SearchOptions& options_;
  const SearchBox& box_;
  ResultsFile& file_;
  const StudyContext context_;
  const RunExecutor executor_;
  const std::uint64_t seed_;
  std::vector<SearchEvaluation> evaluations_;
  std::vector<std::int64_t> batches_;          // the size of each evaluate(), in order
  const std::vector<RecordedTrial> recorded_;  // the file's trials when evaluation began
};

// pagmo's view of the box: the unit cube, fitness = -badness (pagmo minimises), evaluated a
// generation at a time through batch_fitness (member_bfe). Default-constructible as pagmo asks.
struct BoxProblem {
  Evaluator* evaluator = nullptr;
  std::size_t dims = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return {-evaluator->evaluate({x}).front()};
  }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    std::vector<std::vector<double>> points;
    for (std::size_t k = 0; k + dims <= dvs.size(); k += dims) {
      points.emplace_back(dvs.begin() + static_cast<std::ptrdiff_t>(k),
                          dvs.begin() + static_cast<std::ptrdiff_t>(k + dims));
    }
    pagmo::vector_double f;
    for (double b : evaluator->evaluate(points)) f.push_back(-b);
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dims, 0.0), pagmo::vector_double(dims, 1.0)};
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
};

std::vector<std::vector<double>> sobol_points(std::uint64_t seed, std::int64_t count, int dims) {
  std::vector<std::vector<double>> points;
  for (std::int64_t id = 0; id < count; ++id) {
    points.push_back(unit_point(SamplingDesign::sobol, seed, 0, id, count, dims));
  }
  return points;
}

// The swarm's size: enough particles for the box's dimensions, at most the start points; 0 below
// 3, the fewest whose ring (the lbest topology, radius 1) gives each particle a neighbour
// (pagmo's pso_gen reads past its neighbour list with none).
std::size_t swarm_size(std::size_t start, std::size_t dims) {
  const std::size_t size = std::min(start, std::max<std::size_t>(8, dims + 4));
  return size >= 3 ? size : 0;
}

// `generations` of pagmo2's generational particle swarm from the best of the start points, a
// generation (one batch of `size` evaluations) at a time.
void optimise(Evaluator& evaluator, const std::vector<std::vector<double>>& start,
              const std::vector<double>& start_badness, std::size_t dims, std::size_t size,
              std::int64_t generations, std::uint64_t seed, const std::atomic<bool>* stop) {
  if (generations == 0) return;
  std::vector<std::size_t> order(start.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return start_badness[a] > start_badness[b];
  });
  BoxProblem udp;
  udp.evaluator = &evaluator;
  udp.dims = dims;
  pagmo::population population(pagmo::problem(udp), 0u, static_cast<unsigned>(seed));
  for (std::size_t k = 0; k < size; ++k) {
    population.push_back(start[order[k]], {-start_badness[order[k]]});
  }
  // memory: the particles keep their velocities from one generation (evolve) to the next.
  pagmo::pso_gen swarm(1u, 0.7298, 2.05, 2.05, 0.5, 5u, 2u,
                       static_cast<unsigned>(std::min<std::size_t>(4, size - 1)), true,
                       static_cast<unsigned>(seed));
  swarm.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
  for (std::int64_t g = 0; g < generations && !(stop && stop->load()); ++g) {
    population = swarm.evolve(population);
  }
}

// The search's table appended to the resolved configuration: it says how the trials were
// chosen (the objective, whether it is a metric or a requirement's margin, so that a requirement
// named like a metric is not ambiguous, and the sizes of the batches, in the order they run),
// and makes `study --resume` (which would add trials of the study's own design) refuse the file
// as another configuration, and a search's --resume the file of another search's options.
std::string search_record(const SearchOptions& options, const std::vector<std::int64_t>& batches) {
  const bool requirement = options.objective.kind == SearchObjective::Kind::requirement;
  toml::array sizes;
  for (std::int64_t size : batches) sizes.push_back(size);
  toml::table search{{"objective", options.objective.name},
                     {"objective_kind", requirement ? "requirement" : "metric"},
                     {"method", search_method_name(options.method)},
                     {"budget", options.budget},
                     {"batches", std::move(sizes)},
                     {"noise_seeds", options.noise_seeds}};
  if (options.verify) search.insert("verify", options.verify_name);
  std::ostringstream text;
  text << toml::table{{"search", std::move(search)}};
  return "\n" + text.str() + "\n";
}

}  // namespace

SearchOutcome run_search(const LoadedStudy& study, const SearchOptions& options) {
  const StudySpec& spec = study.spec;
  const OptionSpelling spelling = options.spelling;
  if (options.budget < 1) {
    throw InputError(option_text(spelling, "budget", std::to_string(options.budget)) +
                     ": must be at least 1 evaluation");
  }
  SearchOutcome outcome;
  outcome.box = search_box(spec.uncertainty, spec.source);
  const auto dims = outcome.box.dimensions.size();
  check_study_output(spec, options.out);

  // What the method evaluates, known before the file is made (its planned trials).
  const auto corners =
      cube_corners(static_cast<int>(dims), static_cast<std::size_t>(options.budget));
  const bool every_corner = dims < 63 && corners.size() == (std::size_t{1} << dims);
  std::vector<std::vector<double>> start;
  std::size_t size = 0;
  std::int64_t generations = 0;
  if (options.method == SearchMethod::corners) {
    start = corners;
  } else if (options.method == SearchMethod::sobol) {
    start = sobol_points(spec.seed, options.budget, static_cast<int>(dims));
  } else {
    const bool from_corners =
        every_corner && static_cast<std::int64_t>(corners.size()) * 2 <= options.budget;
    start = from_corners ? corners
                         : sobol_points(spec.seed, std::max<std::int64_t>(options.budget / 4, 1),
                                        static_cast<int>(dims));
    size = swarm_size(start.size(), dims);
    if (size > 0) {
      generations = (options.budget - static_cast<std::int64_t>(start.size())) /
                    static_cast<std::int64_t>(size);
    }
    if (generations == 0) {  // a budget too small for a swarm: Sobol points spend all of it
      start = sobol_points(spec.seed, options.budget, static_cast<int>(dims));
      size = 0;
    }
  }
  // The batches: the start points, then a generation of the swarm each.
  std::vector<std::int64_t> batches{static_cast<std::int64_t>(start.size())};
  batches.insert(batches.end(), static_cast<std::size_t>(generations),
                 static_cast<std::int64_t>(size));
  const std::int64_t planned = std::accumulate(batches.begin(), batches.end(), std::int64_t{0});

  ResultsHeader header = results_header(study, planned, std::nullopt);
  header.config += search_record(options, batches);
  header.timeseries_trials =
      spec.timeseries < 0 ? planned : std::min<std::int64_t>(spec.timeseries, planned);
  if (options.resume && options.overwrite) {
    throw InputError(option_text(spelling, "resume") + " and " +
                     option_text(spelling, "overwrite") +
                     " exclude each other (resume continues the file, overwrite replaces it)");
  }
  ResultsFile file = options.resume
                         ? ResultsFile::resume(options.out, header, spelling)
                         : ResultsFile::create(options.out, header, options.overwrite, spelling);
  outcome.repair = file.repair();
  Evaluator evaluator(study, options, outcome.box, file);
  const std::vector<double> badness = evaluator.evaluate(start);
  optimise(evaluator, start, badness, dims, size, generations, spec.seed, options.stop);
  // The file records the planned batches: the search ran them, or (stopped) the first of them.
  const auto& ran = evaluator.batches();
  const bool stopped = options.stop && options.stop->load();
  if (ran.size() > batches.size() || !std::equal(ran.begin(), ran.end(), batches.begin()) ||
      (!stopped && ran.size() != batches.size())) {
    throw std::logic_error("run_search: the swarm evaluated other batches than the file records");
  }
  file.close();

  outcome.evaluations = evaluator.evaluations();
  for (std::size_t k = 1; k < outcome.evaluations.size(); ++k) {
    if (outcome.evaluations[k].badness > outcome.evaluations[outcome.worst].badness) {
      outcome.worst = k;
    }
  }
  const SearchEvaluation& worst = outcome.evaluations[outcome.worst];
  outcome.fixing_options = outcome.box.fixing_options(worst.values);
  if (options.stop && options.stop->load()) return outcome;
  outcome.noise_reruns = evaluator.noise_reruns(worst, options.noise_seeds);
  if (options.verify) {
    // On this process: the executor's ranks run the search's study, not this one.
    const LoadedStudy& verify = *options.verify;
    const StudyContext context = study_context(verify);
    TrialOutcome trial =
        search_trial(verify.spec, outcome.box, worst.trial, trial_seed(spec.seed, 0), worst.point);
    trial.keep_timeseries = false;
    outcome.verified =
        rerun_record(options.objective, run_controller(verify, context, trial, 0).result);
  }
  return outcome;
}

}  // namespace stewartlab
