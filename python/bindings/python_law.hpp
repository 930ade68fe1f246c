#pragma once
// Control laws written in Python, behind the library's Controller and LawSetup, so that
// run_trial and the study runner use them like the built-in ones.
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

// A Python law's parameter: its key, its default (a number, six numbers, or a callable of the
// model giving either) and its documentation.
struct PythonLawParameter {
  LawParameter doc;
  pybind11::object fallback;
};

// The registry entry of a Python law: its reader reads `parameters` from the law's study-file
// table (recorded in the resolved configuration like a built-in law's) and makes a LawSetup that
// calls `factory(model, params)` for each run (params: a dict of floats and 6-arrays). Call with
// the GIL held.
LawEntry python_law_entry(const std::string& name, const std::string& summary,
                          pybind11::object factory, std::vector<PythonLawParameter> parameters);

}  // namespace stewartlab::python
