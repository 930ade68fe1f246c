#pragma once
// Starting worker threads without letting a refused one end the process: the system may refuse
// a thread (no memory for its stack, a process limit); the work then runs on those that exist.
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace stewartlab {

struct StartedThreads {
  std::vector<std::thread> threads;  // each runs the work; join them all
  std::string refusal;               // why the first refused thread was refused ("" if none)
};

using ThreadCreator = std::function<std::thread(const std::function<void()>& work)>;

// Starts up to `wanted` threads running `work`, stopping at the first that `create` refuses
// (std::system_error). `create` is std::thread's constructor unless a test gives another.
StartedThreads start_threads(int wanted, const std::function<void()>& work,
                             const ThreadCreator& create = {});

}  // namespace stewartlab
