#include "stewartlab/study/sampling_design.hpp"

#include <algorithm>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <numeric>
#include <random>

#include "stewartlab/error.hpp"

namespace stewartlab {
namespace {

// The trial's own uniform numbers. The generator and its stream (seed ^ constant) are fixed: a
// random study's numbers are a function of its seed and trial id alone, in every version.
std::vector<double> random_point(std::uint64_t seed, int dims) {
  std::mt19937_64 rng(seed ^ 0x5DEECE66Dull);
  std::vector<double> u(dims);
  for (double& x : u) x = std::generate_canonical<double, 53>(rng);
  return u;
}

// The stratum of trial `id` in dimension `d`: a permutation of 0..trials-1 drawn from the study
// seed and the dimension. It is drawn again for every trial (O(trials) per dimension), which
// costs microseconds next to a run and keeps a trial's point a function of its inputs alone.
std::int64_t stratum(std::uint64_t study_seed, int d, std::int64_t id, std::int64_t trials) {
  std::vector<std::int64_t> order(static_cast<std::size_t>(trials));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(study_seed ^ (0x4C48530000000000ull + static_cast<std::uint64_t>(d)));
  std::shuffle(order.begin(), order.end(), rng);
  return order[static_cast<std::size_t>(id)];
}

}  // namespace

std::vector<double> unit_point(SamplingDesign design, std::uint64_t study_seed, std::uint64_t seed,
                               std::int64_t id, std::int64_t trials, int dims) {
  if (dims == 0) return {};
  switch (design) {
    case SamplingDesign::random:
      return random_point(seed, dims);
    case SamplingDesign::latin_hypercube: {
      if (id < 0 || id >= trials) {
        throw InputError("latin_hypercube: trial " + std::to_string(id) + " outside the " +
                         std::to_string(trials) + " planned trials");
      }
      std::vector<double> u = random_point(seed, dims);
      for (int d = 0; d < dims; ++d) {
        u[d] = (static_cast<double>(stratum(study_seed, d, id, trials)) + u[d]) /
               static_cast<double>(trials);
      }
      return u;
    }
    case SamplingDesign::sobol: {
      boost::random::sobol engine(static_cast<std::size_t>(dims));
      engine.seed(static_cast<boost::uint_least64_t>(id) + 1);
      std::vector<double> u(dims);
      for (double& x : u) x = std::ldexp(static_cast<double>(engine()), -64);
      return u;
    }
  }
  return {};
}

}  // namespace stewartlab
