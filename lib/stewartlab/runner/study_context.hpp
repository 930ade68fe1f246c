#pragma once
// What a study's runs share, computed once before its first trial: Property 1's bounds over the
// poses its runs visit (study/visited_inertia.hpp), for the theory columns.
#include <map>
#include <memory>

#include "stewartlab/nominal/inertia_bounds.hpp"
#include "stewartlab/parsers/study_file.hpp"

namespace stewartlab {

// Theorem 1's V = 1/2 s^T M s is in the plant's own inertia M, so the theory columns use the full
// task inertia (legs included) for the Simbody plant and M0 for the plate plant, whose inertia
// M0 is.
struct StudyContext {
  double m_low = 0.0;  // kg (kg m^2 in rotation): the bounds the theory columns use
  double m_high = 0.0;
  InertiaBounds nominal{};  // M0 over the visited poses
  InertiaBounds full{};     // the Simbody plant's task inertia there (= nominal for the plate)
  // The contexts of the sweep variants that run on a plant of their own (payload, leg masses),
  // by their ControllerSpec::setting.
  std::map<const StudySpec*, std::shared_ptr<const StudyContext>> settings;
};

StudyContext study_context(const LoadedStudy& study);

// The context controller `c`'s runs take: the study's, or its plant variant's.
const StudyContext& controller_context(const StudyContext& context, const StudySpec& spec,
                                       std::size_t c);

}  // namespace stewartlab
