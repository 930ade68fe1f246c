#include "stewartlab/runner/freed_memory_reuse.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc, for the #if below
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace stewartlab {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  constexpr int kMmapThreshold = 32 << 20;  // glibc's DEFAULT_MMAP_THRESHOLD_MAX on 64 bits
  // Setting either one ends glibc's own adjustment of both, so both are set.
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, 2 * kMmapThreshold);
#endif
}

}  // namespace stewartlab
