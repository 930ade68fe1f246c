#pragma once
// How many worker threads one process runs a study's runs on.
#include <string>

#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

// `requested` if above 0; else one per core of `cores` (at least one), except for a study with a
// controller whose law takes its calls one at a time (LawSetup::one_call_at_a_time: a Python law
// holds the interpreter's lock), where a second thread of the process only waits for the first
// and slows both: one. Such a study gains cores from more processes (ranks, shards).
int worker_threads(const StudySpec& spec, int requested, int cores);

// The controller for whose law worker_threads gives one thread where it would give more (the
// first such controller of `spec`); "" when it does not (threads requested, one core, no such
// law). For the note that says why a study runs on one thread.
std::string controller_holding_one_thread(const StudySpec& spec, int requested, int cores);

}  // namespace stewartlab
