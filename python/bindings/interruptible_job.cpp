#include "interruptible_job.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "stewartlab/error.hpp"

namespace py = pybind11;

namespace stewartlab::python {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPollPeriod = std::chrono::milliseconds(100);
// After the wait (stop_wait, or at once on a second signal): the job notices within its own
// poll period, then ends its abandoned runs at their next control step and closes its file.
constexpr auto kCloseGrace = std::chrono::seconds(1);

}  // namespace

void check_stop_wait(const std::string& function, double stop_wait) {
  if (!(stop_wait >= 0.0 && stop_wait <= 1e6)) {
    throw InputError(function + ": stop_wait must be a number of seconds from 0 to 1e6, got " +
                     py::repr(py::float_(stop_wait)).cast<std::string>());
  }
}

JobEnd run_interruptible(const std::shared_ptr<InterruptibleJob>& job, double stop_wait,
                         const std::function<void()>& poll) {
  JobEnd end;
  py::gil_scoped_release release;  // until the end: `end` is built under acquire alone
  std::thread runner([job] {
    try {
      job->run();
    } catch (...) {
      job->failure = std::current_exception();
    }
    job->done = true;
  });
  Clock::time_point deadline;
  while (!job->done) {
    std::this_thread::sleep_for(kPollPeriod);
    if (end.interruption && Clock::now() >= deadline) {
      end.left_behind = !job->done;
      break;
    }
    py::gil_scoped_acquire acquire;
    bool raised = PyErr_CheckSignals() != 0;
    if (!raised && !end.interruption && poll) {
      try {
        poll();
      } catch (py::error_already_set& err) {
        err.restore();  // fetched below as a signal's exception is
        raised = true;
      }
    }
    if (!raised) continue;
    if (!end.interruption) {
      end.interruption.emplace();  // fetches the exception, raised once the job has ended
      job->stop = true;
      deadline =
          Clock::now() + kCloseGrace +
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stop_wait));
    } else {
      PyErr_Clear();  // a second signal: the first one's exception is raised
      job->abort = true;
      deadline = std::min(deadline, Clock::now() + kCloseGrace);
    }
  }
  if (end.left_behind) {
    runner.detach();
  } else {
    runner.join();
  }
  return end;
}

void raise_job_end(JobEnd& end, const InterruptibleJob& job,
                   const std::function<std::string()>& message) {
  if (end.interruption) {
    if (!end.left_behind && job.failure) std::rethrow_exception(job.failure);
    if (!end.interruption->matches(PyExc_KeyboardInterrupt)) throw std::move(*end.interruption);
    PyErr_SetString(PyExc_KeyboardInterrupt, message().c_str());
    throw py::error_already_set();
  }
  if (job.failure) std::rethrow_exception(job.failure);
}

}  // namespace stewartlab::python
