#include "stewartlab/runner/study_context.hpp"

#include "stewartlab/study/visited_inertia.hpp"

namespace stewartlab {

namespace {

StudyContext plant_context(const PlatformModel& model, const StudySpec& spec) {
  StudyContext c;
  const PoseRange visited = visited_poses(spec);
  c.nominal = nominal_inertia_bounds(model, visited);
  // The task-space plant's M is the closed chain's (checked to 1e-9), so both take its bounds.
  c.full = spec.plant != PlantKind::plate ? full_inertia_bounds(model, spec, visited) : c.nominal;
  c.m_low = c.full.m_low;
  c.m_high = c.full.m_high;
  return c;
}

}  // namespace

StudyContext study_context(const LoadedStudy& study) {
  StudyContext c = plant_context(study.model, study.spec);
  for (const ControllerSpec& controller : study.spec.controllers) {
    const StudySpec* setting = controller.setting.get();
    if (setting && !c.settings.count(setting)) {
      c.settings[setting] =
          std::make_shared<const StudyContext>(plant_context(study.model, *setting));
    }
  }
  return c;
}

const StudyContext& controller_context(const StudyContext& context, const StudySpec& spec,
                                       std::size_t c) {
  const StudySpec* setting = spec.controllers[c].setting.get();
  return setting ? *context.settings.at(setting) : context;
}

}  // namespace stewartlab
