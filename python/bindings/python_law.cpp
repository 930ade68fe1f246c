#include "python_law.hpp"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "conversions.hpp"
#include "stewartlab/error.hpp"

namespace py = pybind11;

namespace stewartlab::python {

namespace {

// Keeps this thread's Python thread state from its first call into a law until the thread ends.
// On a thread Python did not start (a study's worker), each gil_scoped_acquire would otherwise
// make and delete a thread state, and Python 3.11 maps and unmaps a frame stack for each: an
// mmap, a munmap and their page faults at every control step, about a quarter of a Python law's
// run spent in the kernel.
class KeptThreadState {
 public:
  KeptThreadState() {
    py::gil_scoped_acquire gil;
    gil.inc_ref();  // one count beyond this scope: the state outlives it
  }
  ~KeptThreadState() {
    // At the thread's end; after the interpreter's end there is nothing left to delete.
    if (!Py_IsInitialized() || _Py_IsFinalizing()) return;
    py::gil_scoped_acquire gil;
    gil.dec_ref();  // the scope's own count then goes, and the state with it
  }
  KeptThreadState(const KeptThreadState&) = delete;
  KeptThreadState& operator=(const KeptThreadState&) = delete;
};

void keep_thread_state() { thread_local KeptThreadState kept; }

}  // namespace

PythonController::PythonController(py::object law, std::string name)
    : law_(std::move(law)), name_(std::move(name)) {
  if (!py::hasattr(law_, "compute")) {
    throw std::invalid_argument("Python law \"" + name_ +
                                "\": its controller has no compute(measurement, reference, dt)");
  }
  compute_ = law_.attr("compute");
  if (py::hasattr(law_, "reset")) reset_ = law_.attr("reset");
}

PythonController::~PythonController() {
  // A study's worker destroys its controller without the GIL.
  py::gil_scoped_acquire gil;
  compute_ = py::object();
  reset_ = py::object();
  law_ = py::object();
}

void PythonController::reset(double t0) {
  keep_thread_state();
  py::gil_scoped_acquire gil;
  try {
    if (reset_) reset_(t0);
  } catch (py::error_already_set& err) {
    // Converted here, under the GIL: the Python exception must not outlive it.
    throw std::runtime_error("Python law \"" + name_ + "\": reset: " + err.what());
  }
}

ControlOutput PythonController::compute(const Measurement& m, const Reference& ref, double dt) {
  keep_thread_state();
  py::gil_scoped_acquire gil;
  try {
    const py::object result = compute_(m, ref, dt);
    if (py::isinstance<ControlOutput>(result)) return result.cast<ControlOutput>();
    ControlOutput out;
    if (py::isinstance<py::tuple>(result) && py::len(result) == 2) {
      const auto pair = result.cast<py::tuple>();
      out.force = pair[0].cast<Vec6>();
      out.s = pair[1].cast<Vec6>();
    } else {
      out.force = result.cast<Vec6>();
    }
    return out;
  } catch (py::error_already_set& err) {
    throw std::runtime_error("Python law \"" + name_ + "\": compute: " + err.what());
  } catch (const py::cast_error&) {
    throw std::runtime_error("Python law \"" + name_ +
                             "\": compute must return six leg forces (N), a (force, s) pair of "
                             "six-vectors or a ControlOutput");
  }
}

namespace {

// A Python law with its parameters read: makes one controller per run.
class PythonLawSetup final : public LawSetup {
 public:
  PythonLawSetup(py::handle factory, py::dict params, std::string name)
      : factory_(py::reinterpret_borrow<py::object>(factory)),
        params_(std::move(params)),
        name_(std::move(name)) {}
  ~PythonLawSetup() override {
    // May be the last owner on a thread without the GIL (the study loader's passes over a
    // [sweep] drop their setups so): the references are moved out and released under it, leaving
    // the members null, so that nothing touches Python after the GIL is given back.
    py::gil_scoped_acquire gil;
    py::object released_factory = std::move(factory_);
    py::dict released_params = std::move(params_);
  }

  bool one_call_at_a_time() const override { return true; }  // each call holds the GIL

  std::unique_ptr<Controller> make(const PlatformModel& model) const override {
    py::gil_scoped_acquire gil;
    try {
      // A copy of the model: the Python object may outlive the caller's.
      return std::make_unique<PythonController>(factory_(model, params_), name_);
    } catch (py::error_already_set& err) {
      throw std::runtime_error("Python law \"" + name_ + "\": its factory failed: " + err.what());
    }
  }

 private:
  py::object factory_;
  py::dict params_;
  std::string name_;
};

const char* const kAllowedDefault =
    "a finite number, a list of finite numbers (the parameter is then a vector of that length), "
    "or a callable of the model giving one";

// Keys of a controller's table that are not its law's parameters: `law` names the law, the
// others are written into the resolved table by the study loader (io/study_file.cpp,
// io/study_sweep.cpp).
const char* const kLoaderKeys[] = {"law", "warnings", "base_controller", "sweep_keys",
                                   "sweep_values"};

bool is_bare_key(const std::string& key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
}

// `value` as a default, or nothing when it is not one (the caller names what is allowed).
std::optional<PythonLawDefault> to_default(py::handle value) {
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value)) return std::nullopt;
  PythonLawDefault out;
  if (is_number(value)) {
    out.values = {py::reinterpret_borrow<py::object>(value).cast<double>()};
  } else if (py::isinstance<py::iterable>(value)) {
    out.number = false;
    try {
      for (py::handle item : value) {
        if (!is_number(item)) return std::nullopt;
        out.values.push_back(py::reinterpret_borrow<py::object>(item).cast<double>());
      }
    } catch (py::error_already_set&) {  // iterable in name only (a NumPy 0-d array)
      return std::nullopt;
    }
  } else {
    return std::nullopt;
  }
  const bool finite = std::all_of(out.values.begin(), out.values.end(),
                                  [](double v) { return std::isfinite(v); });
  if (out.values.empty() || !finite) return std::nullopt;
  return out;
}

PythonLawDefault checked_default(py::handle value, const std::string& where) {
  if (auto found = to_default(value)) return *found;
  throw InputError(where + ": the default must be " + kAllowedDefault + ", got " +
                   py::repr(value).cast<std::string>());
}

// The parameter's value from the law's table, its default when absent: a float, or an array of
// the default's length (one number in the table standing for all, as for a built-in law).
py::object read_parameter(TomlReader& table, const PythonLawParameter& p,
                          const PlatformModel& model, const std::string& law) {
  const std::string& key = p.doc.key;
  const std::string where = "Python law \"" + law + "\": parameter '" + key + "'";
  PythonLawDefault fallback = p.fallback;
  if (p.callable) {
    py::object given;
    try {
      given = p.callable(model);
    } catch (py::error_already_set& err) {
      throw InputError(where + ": its default's callable failed: " + err.what());
    }
    fallback = checked_default(given, where + " (the callable's result)");
  }
  if (fallback.number) return py::float_(table.number_or(key, fallback.values.front()));
  const std::vector<double> values =
      table.numbers_or_scalar(key, fallback.values.size(), fallback.values);
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

}  // namespace

PythonLawParameter python_law_parameter(const std::string& law, const std::string& key,
                                        py::handle spec) {
  const std::string where = "register_law(\"" + law + "\"): parameter '" + key + "'";
  if (!is_bare_key(key)) {
    throw InputError(where + ": a parameter's name must be a bare TOML key (letters, digits, "
                     "'_' and '-'), as a study file's [controllers.NAME] table writes it");
  }
  for (const char* reserved : kLoaderKeys) {
    if (key == reserved) {
      throw InputError(where + ": the study loader uses this key of a controller's table "
                       "itself (law, warnings, base_controller, sweep_keys, sweep_values): "
                       "choose another name");
    }
  }
  PythonLawParameter p;
  p.doc.key = key;
  py::handle value = spec;
  // (default, unit, meaning); three numbers in a tuple are a default.
  if (py::isinstance<py::tuple>(spec) && py::len(spec) == 3) {
    const auto entry = py::reinterpret_borrow<py::tuple>(spec);
    if (py::isinstance<py::str>(entry[1]) && py::isinstance<py::str>(entry[2])) {
      value = entry[0];
      p.doc.unit = entry[1].cast<std::string>();
      p.doc.meaning = entry[2].cast<std::string>();
    }
  }
  if (PyCallable_Check(value.ptr())) {
    p.callable = py::reinterpret_borrow<py::object>(value);
  } else {
    p.fallback = checked_default(value, where);
  }
  return p;
}

LawEntry python_law_entry(const std::string& name, const std::string& summary,
                          py::object factory, std::vector<PythonLawParameter> parameters) {
  std::vector<LawParameter> docs;
  for (const PythonLawParameter& p : parameters) docs.push_back(p.doc);
  struct Kept {
    py::object factory;
    std::vector<PythonLawParameter> parameters;
  };
  // Shared by the entry's copies. Its Python references are released under the GIL, or never:
  // the registry is destroyed after the interpreter, when they must not be touched.
  auto kept = std::shared_ptr<Kept>(new Kept{std::move(factory), std::move(parameters)},
                                    [](Kept* k) {
                                      if (!Py_IsInitialized()) return;  // leaked at exit
                                      py::gil_scoped_acquire gil;
                                      delete k;
                                    });
  return {name, summary, std::move(docs),
          [name, kept](TomlReader& table, const PlatformModel& model,
                       const std::string&) -> std::shared_ptr<const LawSetup> {
            py::gil_scoped_acquire gil;
            py::dict params;
            for (const PythonLawParameter& p : kept->parameters) {
              params[py::str(p.doc.key)] = read_parameter(table, p, model, name);
            }
            return std::make_shared<const PythonLawSetup>(kept->factory, std::move(params), name);
          }};
}

}  // namespace stewartlab::python
