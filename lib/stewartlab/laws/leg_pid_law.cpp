// The MathWorks demo's PID per leg (control/leg_pid.hpp) as a study law; its preload defaults to
// the demo's for the study's model.
#include "stewartlab/config/value_bounds.hpp"
#include "stewartlab/control/leg_pid.hpp"
#include "stewartlab/laws/builtin_laws.hpp"

namespace stewartlab {

LawEntry leg_pid_law() {
  return {"leg_pid",
          "the MathWorks demo's PID on each leg's length, integrator preloaded",
          {{"kp", "N/m", "proportional gain"},
           {"ki", "N/(m s)", "integral gain"},
           {"kd", "N s/m", "derivative gain"},
           {"preload", "N", "initial integral force per leg (default: the demo's, for the model)"}},
          [](TomlReader& t, const PlatformModel& model, const std::string& where) {
            LegPidParams p;
            p.kp = t.number_or("kp", p.kp);
            p.ki = t.number_or("ki", p.ki);
            p.kd = t.number_or("kd", p.kd);
            // An actuator force: bounded like every force of a study.
            const double preload = t.number_or("preload", LegPidParams::demo_preload(model));
            p.preload = t.bounded("preload", preload, kMaxForce, "N");
            p.validate(where);
            return std::make_shared<const ControllerSetup<LegPid, LegPidParams>>(p);
          }};
}

}  // namespace stewartlab
