#pragma once
// The compiled module stewartlab._core, bound by topic: one function per file, called by
// module.cpp in dependency order (a type is bound before a signature names it).
#include <pybind11/pybind11.h>

namespace stewartlab::python {

// Every binding below, with the module's doc and exceptions: the module stewartlab._core
// (module.cpp) and the stewartlab command's embedded one (apps/stewartlab/python_law_host.cpp).
void bind_core(pybind11::module_& m);  // core.cpp

void bind_model(pybind11::module_& m);       // model_bindings.cpp: model, kinematics, terms
void bind_plants(pybind11::module_& m);      // plant_bindings.cpp: plants and the sensor
// model_bindings.cpp: nominal_terms, full_terms (after the plants: they take PlantConditions)
void bind_dynamics_terms(pybind11::module_& m);
void bind_laws(pybind11::module_& m);        // law_bindings.cpp: controllers and the registry
// closed_loop_bindings.cpp: trajectories and one closed-loop run (run_closed_loop)
void bind_closed_loop(pybind11::module_& m);
void bind_studies(pybind11::module_& m);     // study_bindings.cpp: study files and the runner
void bind_search(pybind11::module_& m);      // search_bindings.cpp: the worst-case search

}  // namespace stewartlab::python
