#pragma once
// Counts heap allocations made through global operator new, so that a benchmark can report
// allocations per iteration (the control loop and nominal terms must make none).
#include <cstdint>

namespace stewartlab::bench {

std::uint64_t allocation_count();

}  // namespace stewartlab::bench
