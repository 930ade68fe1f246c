#pragma once
// The comparisons of long runs' numbers with an independent reference (Simbody against the
// task-space plant, a default against a tight run, a law against the paper's claim) skip in the
// sanitizer build (STEWARTLAB_SANITIZED, tests/CMakeLists.txt), where they cost minutes of CI's
// budget: instrumentation does not change the numbers they check, and their code paths run
// there in the shorter tests. Every other build runs them.
#include <gtest/gtest.h>

#ifdef STEWARTLAB_SANITIZED
#define STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS() \
  GTEST_SKIP() << "a comparison of numbers, run by the unsanitized builds"
#else
#define STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS() static_cast<void>(0)
#endif
