#include "python_law.hpp"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include <stdexcept>

#include "stewartlab/config/toml_vec6.hpp"

namespace py = pybind11;

namespace stewartlab::python {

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
  py::gil_scoped_acquire gil;
  try {
    if (reset_) reset_(t0);
  } catch (py::error_already_set& err) {
    // Converted here, under the GIL: the Python exception must not outlive it.
    throw std::runtime_error("Python law \"" + name_ + "\": reset: " + err.what());
  }
}

ControlOutput PythonController::compute(const Measurement& m, const Reference& ref, double dt) {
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
    py::gil_scoped_acquire gil;  // may be the last owner on a thread without it
    factory_ = py::object();
    params_ = py::dict();
  }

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

// The parameter's value from the law's table, its default when absent.
py::object read_parameter(TomlReader& table, const PythonLawParameter& p,
                          const PlatformModel& model, const std::string& law) {
  py::object fallback = p.fallback;
  if (PyCallable_Check(fallback.ptr())) fallback = fallback(model);
  const std::string& key = p.doc.key;
  if (py::isinstance<py::float_>(fallback) || py::isinstance<py::int_>(fallback)) {
    return py::float_(table.number_or(key, fallback.cast<double>()));
  }
  try {
    const Vec6 values = vec6_or_scalar(table, key, fallback.cast<Vec6>());
    return py::array_t<double>(6, values.data());
  } catch (const py::cast_error&) {
    throw std::invalid_argument("Python law \"" + law + "\": the default of parameter '" + key +
                                "' must be a number or six numbers");
  }
}

}  // namespace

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
