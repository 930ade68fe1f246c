#include "stewartlab/mpi/run_message.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace stewartlab {
namespace {

// A field added to these structs must be added here too: the sizes catch one that is not.
// Metrics: 13 Vec6 and 3 doubles, padded to Eigen's 16-byte alignment; it travels whole.
static_assert(std::is_standard_layout_v<Metrics> &&
                  sizeof(Metrics) == ((13 * 6 + 3) * sizeof(double) + 15) / 16 * 16,
              "Metrics changed: update pack_run");
static_assert(sizeof(SignalLog) == 12 * sizeof(std::vector<double>),
              "SignalLog changed: update pack_run");
static_assert(std::is_standard_layout_v<TheoryBounds>, "TheoryBounds must stay plain data");
static_assert(std::is_standard_layout_v<CrosscheckError>, "CrosscheckError must stay plain data");

class Writer {
 public:
  template <class T>
  void raw(const T& value) {
    const char* p = reinterpret_cast<const char*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    raw(static_cast<std::uint64_t>(v.size()));
    const char* p = reinterpret_cast<const char*>(v.data());
    bytes.insert(bytes.end(), p, p + v.size() * sizeof(T));
  }
  std::vector<char> bytes;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& b) : bytes_(b) {}
  template <class T>
  void raw(T& value) {
    take(static_cast<void*>(&value), sizeof(T));
  }
  template <class T>
  void vector(std::vector<T>& v) {
    std::uint64_t n = 0;
    raw(n);
    if (n > (bytes_.size() - at_) / sizeof(T)) throw std::runtime_error("run message cut short");
    v.resize(n);
    take(static_cast<void*>(v.data()), n * sizeof(T));
  }

 private:
  void take(void* to, std::size_t n) {
    if (bytes_.size() - at_ < n) throw std::runtime_error("run message cut short");
    if (n > 0) std::memcpy(to, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

// The same field list for both directions.
template <class Io, class Run>
void fields(Io& io, Run& run) {
  auto& r = run.result;
  io.raw(r.status);
  io.raw(r.metrics);
  io.raw(r.wall_time);
  io.raw(run.crosscheck);
  io.vector(r.requirement_margins);
  io.raw(run.bounds);
  auto& log = r.log;
  io.vector(log.t);
  io.vector(log.q);
  io.vector(log.q_des);
  io.vector(log.e);
  io.vector(log.qdot_meas);
  io.vector(log.force);
  io.vector(log.force_command);
  io.vector(log.s);
  io.vector(log.leg_length);
  io.vector(log.friction);
  io.vector(log.constraint_error);
  io.vector(log.energy);
}

}  // namespace

std::vector<char> pack_run(const ControllerRun& run) {
  Writer w;
  fields(w, run);
  const std::string& message = run.result.message;
  w.vector(std::vector<char>(message.begin(), message.end()));
  return std::move(w.bytes);
}

ControllerRun unpack_run(const std::vector<char>& bytes) {
  ControllerRun out;
  Reader r(bytes);
  fields(r, out);
  std::vector<char> message;
  r.vector(message);
  out.result.message.assign(message.begin(), message.end());
  return out;
}

}  // namespace stewartlab
