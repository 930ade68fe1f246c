#pragma once
// Control laws written in Python, behind the library's Controller and LawSetup, so that
// run_closed_loop and the study runner use them like the built-in ones.
//
// The GIL. C++ work runs with the GIL released (the bindings' call guards); a Python law is
// called from whichever thread runs it (a study's workers) and takes the GIL for each call, so
// Python laws of a study's threads run one at a time while the plants integrate in parallel. No
// lock is held across a call into Python, so the GIL and the library's locks cannot deadlock.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "stewartlab/laws/law_registry.hpp"

namespace stewartlab::python {

// A Python object with reset(t0) (optional) and compute(measurement, reference, dt), which
// returns the six leg forces, a (force, s) pair or a ControlOutput.
class PythonController final : public Controller {
 public:
  // `law`: the object; `name`: for messages. Call with the GIL held.
  PythonController(pybind11::object law, std::string name);
  ~PythonController() override;

  void reset(double t0) override;
  ControlOutput compute(const Measurement& m, const Reference& ref, double dt) override;

 private:
  pybind11::object law_, reset_, compute_;
  std::string name_;
};

// A parameter's default: one number, or a vector of `values.size()` numbers (at least one), all
// finite.
struct PythonLawDefault {
  std::vector<double> values;
  bool number = true;
};

// A Python law's parameter: its key, its default (or a callable of the model giving one, checked
// when it is called) and its documentation.
struct PythonLawParameter {
  LawParameter doc;
  PythonLawDefault fallback;
  pybind11::object callable;  // null unless the default is a callable
};

// register_law's entry `key: spec` of law `law` (spec: a default, or (default, unit, meaning)),
// checked: `key` a bare TOML key that the study loader does not use itself, the default a finite
// number, a sequence of finite numbers (its length the parameter's), or a callable. Throws
// InputError naming register_law, the law and the key. Call with the GIL held.
PythonLawParameter python_law_parameter(const std::string& law, const std::string& key,
                                        pybind11::handle spec);

// The registry entry of a Python law: its reader reads `parameters` from the law's study-file
// table (recorded in the resolved configuration like a built-in law's) and makes a LawSetup that
// calls `factory(model, params)` for each run (params: a dict of floats and arrays, each a
// number or an array of its default's length). Call with the GIL held.
LawEntry python_law_entry(const std::string& name, const std::string& summary,
                          pybind11::object factory, std::vector<PythonLawParameter> parameters);

}  // namespace stewartlab::python
