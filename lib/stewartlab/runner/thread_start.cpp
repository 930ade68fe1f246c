#include "stewartlab/runner/thread_start.hpp"

#include <system_error>

namespace stewartlab {

StartedThreads start_threads(int wanted, const std::function<void()>& work,
                             const ThreadCreator& create) {
  StartedThreads out;
  for (int k = 0; k < wanted; ++k) {
    try {
      out.threads.push_back(create ? create(work) : std::thread(work));
    } catch (const std::system_error& err) {
      out.refusal = err.what();
      break;
    }
  }
  return out;
}

}  // namespace stewartlab
