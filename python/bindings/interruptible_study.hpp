#pragma once
// run_study from Python: the study runs on a thread of its own while the caller's thread, without
// the GIL but for a moment every 100 ms, asks Python whether a signal came (PyErr_CheckSignals
// runs the handlers, hence KeyboardInterrupt). The command line's rules: the first signal stops
// (no new trial; the running ones get at most stop_wait seconds), a second one abandons the
// running trials at once; the finished trials stay in the file.
//
// A running trial that never reaches its next control step (a Python law that sleeps or spins,
// a plant that never reaches the control instant) cannot be abandoned: once the wait is over the
// exception is raised all the same and the study's thread is left behind, owning what it uses,
// with the file as a killed study leaves it (resume completes it).
#include <pybind11/pybind11.h>

#include "stewartlab/runner/study_runner.hpp"

namespace stewartlab::python {

// Call with the GIL held; raises the signal's exception (a KeyboardInterrupt saying what the
// file holds) after a signal, or the study's own error. `progress` (None: nobody) is called by
// the caller's thread as progress(trials_in_file, trials_planned) when a poll finds more trials
// written; an exception it raises stops the study as a signal does and is raised in the end.
StudyReport run_study_until_interrupted(const LoadedStudy& study, StudyOptions options,
                                        const pybind11::object& progress);

}  // namespace stewartlab::python
