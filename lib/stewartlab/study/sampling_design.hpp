#pragma once
// Where in the unit cube each trial's draws come from. Every design gives trial `id` the same
// point whatever the order, thread, rank or shard it runs in: the point depends on the study
// seed, the trial id and (Latin hypercube only) the planned trial count alone.
#include <cstdint>
#include <vector>

namespace stewartlab {

enum class SamplingDesign { random, latin_hypercube, sobol };

// The names of SamplingDesign in study files, in its order.
constexpr const char* kSamplingDesignNames[] = {"random", "latin_hypercube", "sobol"};

// The point in (0, 1)^dims of trial `id` of `trials` (seed: the trial's seed, trial_seed()).
//  - random: independent uniform numbers from the trial's seed.
//  - latin_hypercube: in each dimension the trials 0..trials-1 take the `trials` strata of
//    width 1/trials once each, in an order (a permutation per dimension) drawn from the study
//    seed; within its stratum the point is uniform, from the trial's seed. The strata depend
//    on `trials`: a grown study is a different design (its old trials move).
//  - sobol: point id + 1 of Boost.Random's Sobol sequence in `dims` dimensions (point 0, the
//    origin, is skipped: a normal's quantile is infinite there); not scrambled, so the seed
//    does not change it.
std::vector<double> unit_point(SamplingDesign design, std::uint64_t study_seed, std::uint64_t seed,
                               std::int64_t id, std::int64_t trials, int dims);

}  // namespace stewartlab
