// Control laws: the Controller interface, the registry's laws (built-in, C++ registered by the
// program, or Python), and registering a Python law.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <utility>

#include "bindings.hpp"
#include "conversions.hpp"
#include "python_law.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/laws/law_registry.hpp"

namespace py = pybind11;

namespace stewartlab::python {

namespace {

// A Python value as a TOML node, for a law's parameters given as a dict.
toml::table to_toml(const py::dict& values, const std::string& where);

void append_toml(toml::array& out, py::handle value, const std::string& where);

[[noreturn]] void refuse_value(py::handle value, const std::string& where) {
  throw InputError(where + ": " + py::repr(value).cast<std::string>() +
                   " is not a number, string, sequence or dict");
}

// A Python value as `T`; a value that does not convert (an int past 64 bits) is refused naming
// it rather than with pybind11's bare cast error.
template <class T>
T converted(py::handle value, const std::string& where) {
  try {
    return py::reinterpret_borrow<py::object>(value).cast<T>();
  } catch (const py::cast_error&) {
    refuse_value(value, where);
  } catch (const py::error_already_set&) {
    refuse_value(value, where);
  }
}

template <class Insert>
void to_toml_value(py::handle value, const std::string& where, Insert&& insert) {
  if (py::isinstance<py::bool_>(value)) {
    insert(value.cast<bool>());
  } else if (py::isinstance<py::int_>(value)) {
    insert(converted<std::int64_t>(value, where));
  } else if (is_number(value)) {
    insert(converted<double>(value, where));
  } else if (py::isinstance<py::str>(value)) {
    insert(value.cast<std::string>());
  } else if (py::isinstance<py::dict>(value)) {
    insert(to_toml(value.cast<py::dict>(), where));
  } else if (py::hasattr(value, "__iter__")) {
    toml::array array;
    for (py::handle item : value) append_toml(array, item, where);
    insert(std::move(array));
  } else {
    refuse_value(value, where);
  }
}

void append_toml(toml::array& out, py::handle value, const std::string& where) {
  to_toml_value(value, where, [&](auto&& v) { out.push_back(std::forward<decltype(v)>(v)); });
}

toml::table to_toml(const py::dict& values, const std::string& where) {
  toml::table out;
  for (const auto& [key, value] : values) {
    const std::string name = py::str(key);
    to_toml_value(value, where + ": key '" + name + "'",
                  [&](auto&& v) { out.insert(name, std::forward<decltype(v)>(v)); });
  }
  return out;
}

void bind_controller(py::module_& m) {
  py::class_<Reference>(m, "Reference", "The desired motion q^d at one instant.")
      .def(py::init<>())
      .def_readwrite("q", &Reference::q, "m, rad")
      .def_readwrite("q_dot", &Reference::q_dot, "m/s, rad/s")
      .def_readwrite("q_ddot", &Reference::q_ddot, "m/s^2, rad/s^2");
  py::class_<ControlOutput>(m, "ControlOutput", "A law's leg forces and generalized error s.")
      .def(py::init<>())
      .def(py::init<const Vec6&, const Vec6&>(), py::arg("force"), py::arg("s"))
      .def_readwrite("force", &ControlOutput::force, "N, leg forces (positive extends)")
      .def_readwrite("s", &ControlOutput::s, "the law's sliding error (NaN: none)");
  py::class_<Controller>(m, "Controller",
                         "A control law's per-run controller (from Law.make()).")
      .def("reset", &Controller::reset, py::arg("t0"), "Clears per-run state for a run at t0.")
      .def("compute", &Controller::compute, py::arg("measurement"), py::arg("reference"),
           py::arg("dt"), "The ControlOutput to hold for the next control period dt (s).");
  py::class_<TheoryBounds>(m, "TheoryBounds", "Theorem-1-style bounds of a law, if it has them.")
      .def_readonly("available", &TheoryBounds::available, "whether the law gives bounds")
      .def_readonly("delta", &TheoryBounds::delta, "bound on ||s||")
      .def_readonly("e_bound", &TheoryBounds::e_bound, "|e_i| (m, rad)")
      .def_readonly("e_dot_bound", &TheoryBounds::e_dot_bound, "|e_dot_i|")
      .def_readonly("t1", &TheoryBounds::t1, "s, settling time estimate");
  py::class_<LawSetup, std::shared_ptr<LawSetup>>(
      m, "Law", "A control law with its parameters read and validated (from make_law()).")
      .def("make", &LawSetup::make, py::arg("model"), py::keep_alive<0, 2>(),
           "A new Controller for one run on `model`.")
      .def("bounds", &LawSetup::bounds, py::arg("m_low"), py::arg("m_high"),
           py::arg("s_initial_norm"), "The theory's bounds given ||s(t0)||.");
}

py::dict law_info(const std::string& name) {
  const LawEntry& entry = law_registry().find(name);
  py::list parameters;
  for (const LawParameter& p : entry.parameters) {
    parameters.append(py::dict(py::arg("key") = p.key, py::arg("unit") = p.unit,
                               py::arg("meaning") = p.meaning));
  }
  return py::dict(py::arg("name") = entry.name, py::arg("summary") = entry.summary,
                  py::arg("parameters") = parameters);
}

std::shared_ptr<LawSetup> make_law(const std::string& name, const PlatformModel& model,
                                   const py::dict& params) {
  const std::string where = "law \"" + name + "\" from Python";
  const LawEntry& entry = law_registry().find(name);
  const toml::table table = to_toml(params, where);
  TomlReader reader(table, where, "");
  auto setup = entry.read(reader, model, where);
  reader.reject_unknown_keys();
  return std::const_pointer_cast<LawSetup>(setup);
}

// Where each Python law was registered: the module whose import registered it (its name and
// file), so that a study on several processes (stewartlab.run_study's processes) imports the
// same module in each. It is the innermost frame running a module's top level ("<module>"): a
// file that calls a helper of another module which calls register_law is the one to import.
// "__main__" (a script, an interactive session, a notebook's cell) cannot be imported again
// without running it. Read and written under the GIL.
std::map<std::string, std::pair<std::string, std::optional<std::string>>>& law_origins() {
  static std::map<std::string, std::pair<std::string, std::optional<std::string>>> origins;
  return origins;
}

std::pair<std::string, std::optional<std::string>> registering_module() {
  py::object frame = py::module_::import("sys").attr("_getframe")(0);
  for (; !frame.is_none(); frame = frame.attr("f_back")) {
    if (frame.attr("f_code").attr("co_name").cast<std::string>() != "<module>") continue;
    const py::dict globals = frame.attr("f_globals");
    std::optional<std::string> file;
    if (globals.contains("__file__") && py::isinstance<py::str>(globals["__file__"])) {
      file = globals["__file__"].cast<std::string>();
    }
    const std::string module =
        globals.contains("__name__") ? py::str(globals["__name__"]).cast<std::string>() : "?";
    return {module, file};
  }
  return {"__main__", std::nullopt};  // called from no module's code: a C++ embedding program
}

void register_law(const std::string& name, py::object factory, const py::dict& params,
                  const std::string& summary) {
  if (name.empty()) {
    throw InputError("register_law: the name must not be empty (a study's controllers name "
                     "the law by it: law = \"NAME\")");
  }
  if (!PyCallable_Check(factory.ptr())) {
    throw InputError("register_law(\"" + name + "\"): the factory must be callable as "
                     "factory(model, params)");
  }
  // Every parameter is checked before the law is registered: a refused call registers nothing.
  std::vector<PythonLawParameter> parameters;
  for (const auto& [key, value] : params) {
    parameters.push_back(python_law_parameter(name, py::str(key), value));
  }
  law_registry().add(python_law_entry(name, summary.empty() ? "a law written in Python" : summary,
                                      std::move(factory), std::move(parameters)));
  law_origins()[name] = registering_module();
}

py::object law_origin(const std::string& name) {
  const auto found = law_origins().find(name);
  if (found == law_origins().end()) return py::none();
  return py::make_tuple(found->second.first, found->second.second);
}

void bind_registry(py::module_& m) {
  m.def(
      "laws", [] { return law_registry().names(); },
      "The names of the registered control laws (built-in, C++ and Python), sorted.");
  m.def("law_info", &law_info, py::arg("name"),
        "A law's name, summary and parameters (key, unit, meaning); an unknown name raises "
        "InputError listing the registered ones.");
  m.def("make_law", &make_law, py::arg("name"), py::arg("model"), py::arg("params") = py::dict(),
        "The law `name` with parameters from a dict (keys as in its study-file table; absent "
        "ones take their defaults), read and validated as from a study file: a bad value or "
        "unknown key raises InputError (a ValueError) naming the key.");
  m.def("register_law", &register_law, py::arg("name"), py::arg("factory"),
        py::arg("params") = py::dict(), py::arg("summary") = "",
        "Registers a control law written in Python, for make_law() and study files "
        "([controllers.X] law = \"name\"). factory(model, params) returns an object with "
        "compute(measurement, reference, dt) -> six leg forces, a (force, s) pair or a "
        "ControlOutput, and optionally reset(t0); it is called once per run, params being a "
        "dict of the parameters' values (floats, or arrays of the default's length). `params` "
        "maps each key (a bare TOML key, not law) to its default (a finite number, a list of "
        "finite numbers of any length, or a callable of the model giving one) or to a tuple "
        "(default, unit, meaning); a study's table gives a vector as that many numbers or one "
        "number for all. An empty or registered name, a bad key or a bad default raises "
        "InputError (a ValueError) naming it, and registers nothing.");
  m.def("_law_origin", &law_origin, py::arg("name"),
        "(module name, file or None) of the module whose import registered the Python law "
        "`name`; None for a law not registered from Python. For run_study's processes.");
}

}  // namespace

void bind_laws(py::module_& m) {
  bind_controller(m);
  bind_registry(m);
}

}  // namespace stewartlab::python
