// keep_freed_memory_for_reuse: blocks of a quarter megabyte freed together and allocated again,
// as a kept trial's signal log is from one trial to the next, find their pages still mapped.
// glibc's default returns them: the first round maps each block on its own (above the 128 KiB
// mmap threshold), which raises the threshold to that size and the trim threshold to twice it,
// so that the next rounds take them from the arena and trim its top of 3 MiB on free, and every
// round faults its pages in again (about 800).
#include "stewartlab/runner/freed_memory_reuse.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstring>
#include <memory>
#include <vector>

namespace stewartlab {
namespace {

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// The page faults of a round: 12 blocks of 256 KiB (a 5001-sample signal of six doubles is
// 240 KB) allocated, filled and freed together.
long faults_of_a_round() {
  constexpr std::size_t kBlock = 256u << 10;
  const long before = minor_faults();
  std::vector<std::unique_ptr<char[]>> blocks;
  for (int i = 0; i < 12; ++i) {
    blocks.emplace_back(new char[kBlock]);
    std::memset(blocks.back().get(), 1, kBlock);
  }
  volatile char last = blocks.back()[kBlock - 1];  // the fills are read: not optimised away
  (void)last;
  blocks.clear();
  return minor_faults() - before;
}

TEST(FreedMemoryReuse, BlocksFreedTogetherAreReusedWithoutPageFaults) {
#if !defined(__GLIBC__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the setting is glibc malloc's (the sanitizers bring their own allocator)";
#endif
  keep_freed_memory_for_reuse();
  keep_freed_memory_for_reuse();  // idempotent
  faults_of_a_round();            // the first round maps the arena's pages
  EXPECT_LT(faults_of_a_round(), 50);
  EXPECT_LT(faults_of_a_round(), 50);
}

}  // namespace
}  // namespace stewartlab
