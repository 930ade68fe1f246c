#include <type_traits>

#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

std::unique_ptr<Controller> make_controller(const PlatformModel& model,
                                            const ControllerSpec& spec) {
  return std::visit(
      [&](const auto& p) -> std::unique_ptr<Controller> {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, TsmcPrototypeParams>) {
          return std::make_unique<TsmcPrototype>(model, p);
        } else if constexpr (std::is_same_v<P, RobustNonlinearParams>) {
          return std::make_unique<RobustNonlinear>(model, p);
        } else if constexpr (std::is_same_v<P, CtsmcParams>) {
          return std::make_unique<Ctsmc>(model, p);
        } else if constexpr (std::is_same_v<P, LegPidParams>) {
          return std::make_unique<LegPid>(model, p);
        } else {
          return std::make_unique<ComputedTorque>(model, p);
        }
      },
      spec.params);
}

}  // namespace stewartlab
