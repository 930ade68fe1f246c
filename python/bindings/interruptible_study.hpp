#pragma once
// run_study from Python, interruptible as the command line is (interruptible_job.hpp): the
// first signal stops (no new trial; the running ones get at most stop_wait seconds), a second
// one abandons the running trials at once; the finished trials stay in the file.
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
