#include "stewartlab/mpi/mpi_study.hpp"

#include <mpi.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>

#include "stewartlab/error.hpp"
#include "stewartlab/mpi/run_message.hpp"
#include "stewartlab/runner/worker_threads.hpp"

namespace stewartlab {
namespace {

enum Tag : int { kHello = 1, kJob, kResult, kAlive, kStop, kBye };

// A run handed to a rank (kJob, then the packed trial), and the head of its answer (kResult,
// then the packed run, or the error's text when failed).
struct JobMessage {
  std::int64_t slot = 0, trial = 0, controller = 0, failed = 0;
};

constexpr auto kHeartbeat = std::chrono::seconds(1);
// Rank 0 keeps this many runs per worker thread handed out, so that a worker has its next run
// queued when one ends and never waits for rank 0 between runs.
constexpr int kSlotsPerWorkerThread = 2;

// Polling for messages: quick after one, backing off to at most 2 ms when none comes, so that
// an idle loop costs little CPU (every poll drives MPI's progress engine).
class Backoff {
 public:
  void reset() { wait_ = std::chrono::microseconds(50); }
  void idle() {
    std::this_thread::sleep_for(wait_);
    wait_ = std::min(wait_ * 2, std::chrono::microseconds(2000));
  }

 private:
  std::chrono::microseconds wait_{50};
};

using Clock = std::chrono::steady_clock;

bool launched_as_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* v = std::getenv(name)) return std::atoi(v) > 1;
  }
  return std::getenv("PMIX_RANK") != nullptr;  // srun with PMIx: the size is known after init
}

double rank_timeout() {
  const char* text = std::getenv("STEWARTLAB_RANK_TIMEOUT");
  if (!text) return 60.0;
  char* end = nullptr;
  const double t = std::strtod(text, &end);
  if (end == text || *end || !(t > 0.0 && t <= 1e6)) {
    throw InputError(std::string("STEWARTLAB_RANK_TIMEOUT='") + text +
                     "': expected seconds between 0 and 1e6");
  }
  return t;
}

// 0: this node's cores shared by the ranks on it (worker_threads' choice for that share).
int threads_per_rank(const StudySpec& spec, int threads) {
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int ranks = local ? std::max(1, std::atoi(local)) : 1;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  return worker_threads(spec, threads, cores / ranks);
}

void send(const void* data, int bytes, int to, int tag) {
  if (MPI_Send(data, bytes, MPI_BYTE, to, tag, MPI_COMM_WORLD) != MPI_SUCCESS) {
    throw std::runtime_error("sending to MPI rank " + std::to_string(to) + " failed");
  }
}

// Messages sent without blocking (a job, or an answer holding signals, may be past MPI's eager
// limit: a blocking send would wait for the receiver), each buffer kept until its send completes.
using Sends = std::deque<std::pair<MPI_Request, std::vector<char>>>;

// Starts sending `message` to `to`, its buffer then in `sends`; false when MPI refuses.
bool send_without_blocking(Sends& sends, std::vector<char> message, int to, int tag) {
  auto& [request, buffer] = sends.emplace_back(MPI_REQUEST_NULL, std::move(message));
  return MPI_Isend(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, to, tag,
                   MPI_COMM_WORLD, &request) == MPI_SUCCESS;
}

// Frees the buffers of the sends that have completed.
void drop_completed(Sends& sends) {
  for (auto it = sends.begin(); it != sends.end();) {
    int done = 0;
    MPI_Test(&it->first, &done, MPI_STATUS_IGNORE);
    it = done ? sends.erase(it) : it + 1;
  }
}

// The next message from `from` (MPI_ANY_SOURCE: anyone), if one is there.
bool receive(int from, int& source, int& tag, std::vector<char>& bytes) {
  int flag = 0;
  MPI_Status status;
  if (MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status) != MPI_SUCCESS || !flag) {
    return false;
  }
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  bytes.resize(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  source = status.MPI_SOURCE;
  tag = status.MPI_TAG;
  return true;
}

}  // namespace

struct MpiStudy::Impl {
  bool started = false;
  int rank = 0, size = 1;
  bool served = false;
  double timeout = 60.0;

  // Rank 0.
  const LoadedStudy* study = nullptr;
  StudyContext context;
  std::vector<int> slot_rank;  // the rank running each slot (0: a thread of this one)
  struct Pending {
    JobMessage job;
    std::vector<char> trial;  // pack_trial's
    int rank = 0;
    bool sent = false, done = false;
    std::string error;
    ControllerRun result;
  };
  std::mutex mutex;
  std::condition_variable answered;
  std::map<std::int64_t, Pending> pending;  // by slot
  std::vector<Clock::time_point> last_heard;
  std::set<int> lost;
  std::atomic<bool> quit{false};
  std::thread comm;
  // Jobs on their way (the communication thread's alone): sent without blocking, since a job
  // (its head and trial) may be too long for MPI to buffer, and a blocking send to a lost rank
  // would then never return. Each buffer lives until its send completes, or until the end.
  Sends sending;

  ControllerRun run(int slot, const TrialOutcome& trial, std::size_t c,
                    const std::atomic<bool>* abandon);
  void communicate();
  void end_rank0();
  void end_worker();
};

MpiStudy::MpiStudy() : impl_(std::make_unique<Impl>()) {
  if (!launched_as_ranks()) return;
  impl_->timeout = rank_timeout();
  int provided = 0;
  // One thread at a time calls MPI: rank 0's communication thread, a worker's main thread.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI library cannot be used from a thread other than main");
  }
  // Errors are returned (a lost rank is then reported), not fatal.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &impl_->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &impl_->size);
  impl_->started = true;
  if (impl_->rank > 0) {
    // Rank 0 decides when to stop (its Ctrl-C handling); a worker ends when it says so.
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, SIG_IGN);
    std::signal(SIGUSR1, SIG_IGN);  // mpirun forwards it to every rank: rank 0 stops the study
  }
}

MpiStudy::~MpiStudy() {
  if (!impl_->started) return;
  if (impl_->rank == 0) {
    impl_->end_rank0();
  } else {
    impl_->end_worker();
  }
}

bool MpiStudy::is_worker() const { return impl_->started && impl_->rank > 0; }

std::optional<RunExecutor> MpiStudy::attach(const LoadedStudy& study, int threads) {
  Impl& m = *impl_;
  if (!m.started || m.size < 2) return std::nullopt;
  m.study = &study;
  m.context = study_context(study);
  m.slot_rank.assign(static_cast<std::size_t>(threads_per_rank(study.spec, threads)), 0);
  m.last_heard.assign(static_cast<std::size_t>(m.size), Clock::now());
  for (int r = 1; r < m.size; ++r) {
    std::int64_t worker_threads = 0;  // 0: the worker could not load the study
    MPI_Recv(&worker_threads, sizeof worker_threads, MPI_BYTE, r, kHello, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    m.slot_rank.insert(m.slot_rank.end(),
                       static_cast<std::size_t>(kSlotsPerWorkerThread * worker_threads), r);
  }
  m.comm = std::thread([&m] { m.communicate(); });
  return RunExecutor{
      static_cast<int>(m.slot_rank.size()),
      [&m](int slot, const TrialOutcome& trial, std::size_t c, const std::atomic<bool>* abandon) {
        return m.run(slot, trial, c, abandon);
      }};
}

ControllerRun MpiStudy::Impl::run(int slot, const TrialOutcome& trial, std::size_t c,
                                  const std::atomic<bool>* abandon) {
  const int to = slot_rank.at(static_cast<std::size_t>(slot));
  if (to == 0) return run_controller(*study, context, trial, c, abandon);
  std::unique_lock<std::mutex> lock(mutex);
  Pending& p = pending[slot];
  p = Pending{};
  p.job = {slot, trial.id, static_cast<std::int64_t>(c), 0};
  p.trial = pack_trial(trial);
  p.rank = to;
  while (!p.done && p.error.empty()) {
    if (abandon && abandon->load()) {
      pending.erase(slot);  // its answer, if it comes, is dropped
      return {};
    }
    answered.wait_for(lock, std::chrono::milliseconds(100));
  }
  if (!p.error.empty()) {
    const std::string error = p.error;
    pending.erase(slot);
    throw std::runtime_error(error);
  }
  auto result = std::move(p.result);
  pending.erase(slot);
  return result;
}

// Rank 0's communication thread: sends the slots' runs, takes the answers, watches for lost
// ranks.
void MpiStudy::Impl::communicate() {
  std::vector<char> bytes;
  Backoff backoff;
  while (!quit) {
    bool busy = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (auto& [slot, p] : pending) {
        if (p.sent || lost.count(p.rank)) continue;
        p.sent = true;
        busy = true;
        std::vector<char> message(sizeof p.job);
        std::memcpy(message.data(), &p.job, sizeof p.job);
        message.insert(message.end(), p.trial.begin(), p.trial.end());
        if (!send_without_blocking(sending, std::move(message), p.rank, kJob)) {
          lost.insert(p.rank);
        }
      }
    }
    drop_completed(sending);
    int source = 0, tag = 0;
    if (receive(MPI_ANY_SOURCE, source, tag, bytes)) {
      busy = true;
      last_heard[static_cast<std::size_t>(source)] = Clock::now();
      if (tag == kResult && bytes.size() >= sizeof(JobMessage)) {
        JobMessage head;
        std::memcpy(&head, bytes.data(), sizeof head);
        std::vector<char> body(bytes.begin() + sizeof head, bytes.end());
        std::lock_guard<std::mutex> lock(mutex);
        auto it = pending.find(head.slot);
        if (it != pending.end() && it->second.sent && it->second.job.trial == head.trial &&
            it->second.job.controller == head.controller) {
          if (head.failed) {
            it->second.error = std::string(body.begin(), body.end());
          } else {
            it->second.result = unpack_run(body);
            it->second.done = true;
          }
          answered.notify_all();
        }
      }
    }
    {
      // A rank holding a run that has sent nothing (not even its heartbeat) for `timeout`.
      std::lock_guard<std::mutex> lock(mutex);
      const auto now = Clock::now();
      for (auto& [slot, p] : pending) {
        const double silent =
            std::chrono::duration<double>(now - last_heard[static_cast<std::size_t>(p.rank)])
                .count();
        if (p.done || !p.error.empty()) continue;
        if (lost.count(p.rank) || (p.sent && silent > timeout)) {
          lost.insert(p.rank);
          p.error = "MPI rank " + std::to_string(p.rank) + " was lost (nothing heard from it for " +
                    std::to_string(static_cast<int>(silent)) +
                    " s, STEWARTLAB_RANK_TIMEOUT): its runs are lost; the file keeps every whole "
                    "trial before them and --resume completes it";
          answered.notify_all();
        }
      }
    }
    if (busy) {
      backoff.reset();
    } else {
      backoff.idle();
    }
  }
}

void MpiStudy::Impl::end_rank0() {
  quit = true;
  if (comm.joinable()) comm.join();
  // Jobs still on their way complete on their own (a live worker takes them before kStop);
  // their buffers stay until MPI_Finalize, which `sending` outlives.
  for (auto& send : sending) {
    if (send.first != MPI_REQUEST_NULL) MPI_Request_free(&send.first);
  }
  if (!lost.empty()) {
    // MPI cannot end normally with a lost rank; the file is closed already.
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  std::set<int> waiting;
  for (int r = 1; r < size; ++r) {
    waiting.insert(r);
    if (MPI_Send(nullptr, 0, MPI_BYTE, r, kStop, MPI_COMM_WORLD) != MPI_SUCCESS) {
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
  // Every worker answers kStop with kBye, after what it was sending (dropped here).
  std::vector<char> bytes;
  auto heard = Clock::now();
  while (!waiting.empty()) {
    int source = 0, tag = 0;
    if (receive(MPI_ANY_SOURCE, source, tag, bytes)) {
      heard = Clock::now();
      if (tag == kBye) waiting.erase(source);
    } else if (std::chrono::duration<double>(Clock::now() - heard).count() > timeout) {
      MPI_Abort(MPI_COMM_WORLD, 1);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  MPI_Finalize();
}

void MpiStudy::Impl::end_worker() {
  if (!served) {
    // Could not serve (its study did not load): no slots for it, then the same ending.
    const std::int64_t none = 0;
    MPI_Send(&none, sizeof none, MPI_BYTE, 0, kHello, MPI_COMM_WORLD);
    std::vector<char> bytes;
    int source = 0, tag = 0;
    while (!(receive(0, source, tag, bytes) && tag == kStop)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kBye, MPI_COMM_WORLD);
  MPI_Finalize();
}

int MpiStudy::serve(const LoadedStudy& study, int threads) {
  Impl& m = *impl_;
  const std::int64_t count = threads_per_rank(study.spec, threads);
  const StudyContext context = study_context(study);
  send(&count, sizeof count, 0, kHello);
  m.served = true;

  std::mutex mutex;
  std::condition_variable wake;
  std::deque<std::pair<JobMessage, TrialOutcome>> jobs;
  std::deque<std::vector<char>> answers;  // JobMessage head, then the run or the error
  std::atomic<bool> abandon{false};
  bool quit = false;
  auto compute = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    while (true) {
      wake.wait(lock, [&] { return quit || !jobs.empty(); });
      if (quit) return;
      auto [job, trial] = std::move(jobs.front());
      jobs.pop_front();
      lock.unlock();
      std::vector<char> body;
      try {
        body = pack_run(run_controller(study, context, trial,
                                       static_cast<std::size_t>(job.controller), &abandon));
      } catch (const std::exception& err) {
        job.failed = 1;
        const std::string text = err.what();
        body.assign(text.begin(), text.end());
      }
      std::vector<char> answer(sizeof job);
      std::memcpy(answer.data(), &job, sizeof job);
      answer.insert(answer.end(), body.begin(), body.end());
      lock.lock();
      answers.push_back(std::move(answer));
    }
  };
  std::vector<std::thread> pool;
  for (std::int64_t k = 0; k < count; ++k) pool.emplace_back(compute);

  std::vector<char> bytes;
  Sends sending;  // answers on their way
  auto beat = Clock::now();
  Backoff backoff;
  while (true) {
    bool busy = false;
    int source = 0, tag = 0;
    if (receive(0, source, tag, bytes)) {
      busy = true;
      if (tag == kStop) break;
      if (tag == kJob && bytes.size() >= sizeof(JobMessage)) {
        JobMessage job;
        std::memcpy(&job, bytes.data(), sizeof job);
        TrialOutcome trial = unpack_trial(bytes, sizeof job, study.spec.controllers.size());
        std::lock_guard<std::mutex> lock(mutex);
        jobs.emplace_back(job, std::move(trial));
        wake.notify_one();
      }
    }
    std::deque<std::vector<char>> ready;
    {
      std::lock_guard<std::mutex> lock(mutex);
      ready.swap(answers);
    }
    // Not blocking: a blocking send would spin here until rank 0's communication thread polls.
    for (auto& answer : ready) {
      if (!send_without_blocking(sending, std::move(answer), 0, kResult)) {
        throw std::runtime_error("sending to MPI rank 0 failed");
      }
      busy = true;
    }
    drop_completed(sending);
    if (Clock::now() - beat >= kHeartbeat) {
      send(nullptr, 0, 0, kAlive);
      beat = Clock::now();
    }
    if (busy) {
      backoff.reset();
    } else {
      backoff.idle();
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    quit = true;
    abandon = true;
  }
  wake.notify_all();
  for (auto& t : pool) t.join();
  // Rank 0 takes (and drops) every message until this rank's kBye, so these complete; their
  // buffers must live until then.
  for (drop_completed(sending); !sending.empty(); drop_completed(sending)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return 0;
}

}  // namespace stewartlab
