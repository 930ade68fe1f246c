#pragma once
// The control laws a study can name, by name. A law is one file (laws/<name>_law.cpp for the
// built-in ones): it reads its parameters from its study-file table through TomlReader (so
// defaults land in the resolved configuration), validates them, builds its Controller and, where
// the paper gives them, its Theorem-1-style bounds. The study reader, the runner and
// `stewartlab laws` only go through here.
//
// Registration. Built-in laws are added by an explicit list in law_registry.cpp, not by static
// objects in their own files: libstewartlab is a static library, and the linker drops archive
// members nothing references, so self-registering objects there would silently vanish from
// programs (or appear in some and not others). A law outside the library comes in a plugin the
// stewartlab command loads (law_plugin.hpp, law_libraries.hpp), registers with a static
// LawRegistrar in a program's own sources (object files given to the linker are always kept),
// or by calling law_registry().add() before loading a study (how a Python law enters: a
// LawEntry whose reader wraps its table and returns a LawSetup).
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/control/robust_term.hpp"
// A law's reader takes its parameters through TomlReader, six-number ones by vec6_or_scalar:
// both come with this header, so that a law includes no config/ header of its own.
#include "stewartlab/config/toml_reader.hpp"
#include "stewartlab/config/toml_vec6.hpp"
#include "stewartlab/laws/theory_bounds.hpp"
#include "stewartlab/model/platform_model.hpp"

namespace stewartlab {

// What a trial changes in the laws' own parameters (uncertainty.friction_hat_scale): by default
// nothing. The same for every controller of the trial (paired comparison).
struct LawVariation {
  Vec6 friction_hat_scale = Vec6::Ones();  // multiplies a_hat_f, per leg
};

// One controller's law with its parameters read and validated: immutable, shared by the runs of
// a study (each run makes its own Controller, which owns the per-run state).
class LawSetup {
 public:
  virtual ~LawSetup() = default;
  virtual std::unique_ptr<Controller> make(const PlatformModel& model) const = 0;
  // The controller of a run under a trial's `variation`. A law whose parameter struct has a
  // Vec6 `friction_hat` (through ControllerSetup) takes its scale; any other is make()'s.
  virtual std::unique_ptr<Controller> make_varied(const PlatformModel& model,
                                                  const LawVariation& /*variation*/) const {
    return make(model);
  }
  // The theory's bounds given ||s(t0)||; not available unless the law overrides this.
  virtual TheoryBounds bounds(double /*m_low*/, double /*m_high*/,
                              double /*s_initial_norm*/) const {
    return {};
  }
  // The law's robust term v (robust_term.hpp), for the sampled-loop check; null without one.
  virtual const RobustTermParams* robust_term() const { return nullptr; }
  // Whether its controllers' calls run one at a time in a process whatever the threads (a
  // Python law: the interpreter's lock); a study of such a law runs one thread per process by
  // default (runner/worker_threads.hpp).
  virtual bool one_call_at_a_time() const { return false; }
};

// A LawSetup holding a law's parameter struct, reachable by type (dynamic_cast) for tests and
// tools that want the values.
template <class Params>
class LawSetupOf : public LawSetup {
 public:
  explicit LawSetupOf(Params params) : params(std::move(params)) {}
  const Params params;
};

// Whether a parameter struct has the friction estimate a_hat_f, `Vec6 friction_hat`.
template <class Params, class = void>
struct has_friction_hat : std::false_type {};
template <class Params>
struct has_friction_hat<Params, std::void_t<decltype(Params::friction_hat)>>
    : std::is_same<decltype(Params::friction_hat), Vec6> {};

// The usual one: a Controller class built from (model, params); derive to add bounds().
template <class Law, class Params>
class ControllerSetup : public LawSetupOf<Params> {
 public:
  using LawSetupOf<Params>::LawSetupOf;
  std::unique_ptr<Controller> make(const PlatformModel& model) const override {
    return std::make_unique<Law>(model, this->params);
  }
  std::unique_ptr<Controller> make_varied(const PlatformModel& model,
                                          const LawVariation& variation) const override {
    if constexpr (has_friction_hat<Params>::value) {
      Params varied = this->params;
      varied.friction_hat = varied.friction_hat.cwiseProduct(variation.friction_hat_scale);
      return std::make_unique<Law>(model, varied);
    } else {
      return make(model);
    }
  }
};

// A parameter as `stewartlab laws` lists it; its default is what the law's reader resolves for an
// empty table, so it is never written twice.
struct LawParameter {
  std::string key;      // in the study file's [controllers.<name>] table
  std::string unit;     // SI, "1" for dimensionless
  std::string meaning;  // one line
};

struct LawEntry {
  std::string name;
  std::string summary;  // one line: what the law is, and its source
  std::vector<LawParameter> parameters;
  // Reads and validates the parameters from the law's table (every key through `table`, so
  // unknown keys are caught by the caller); errors are InputError naming `where`, the file and
  // the key.
  std::function<std::shared_ptr<const LawSetup>(TomlReader& table, const PlatformModel& model,
                                                const std::string& where)>
      read;
};

class LawRegistry {
 public:
  // Throws InputError if a law of that name is already registered.
  void add(LawEntry entry);
  // Throws InputError listing the registered names if there is none called `name`.
  const LawEntry& find(const std::string& name) const;
  std::vector<std::string> names() const;  // sorted

 private:
  mutable std::mutex mutex_;
  std::map<std::string, LawEntry> entries_;  // node-based: references stay valid on add
};

// The process's registry, with the built-in laws in it.
LawRegistry& law_registry();

// Registers a law at static initialization: `static LawRegistrar r{LawEntry{...}};` in a .cpp
// of the program (not of a static library: see the note at the top). A clash of names ends the
// program with the registry's message.
struct LawRegistrar {
  explicit LawRegistrar(LawEntry entry) { law_registry().add(std::move(entry)); }
};

}  // namespace stewartlab
