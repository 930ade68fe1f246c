// The computed-torque PD on the nominal model (control/computed_torque.hpp) as a study law.
#include "stewartlab/control/computed_torque.hpp"
#include "stewartlab/config/toml_vec6.hpp"
#include "stewartlab/laws/builtin_laws.hpp"
#include "stewartlab/laws/shared_law_tables.hpp"

namespace stewartlab {

LawEntry computed_torque_law() {
  return {"computed_torque",
          "computed-torque PD on the nominal plate model, a baseline",
          {{"kp", "1/s^2", "diag of the PD's stiffness (six numbers or one)"},
           {"kd", "1/s", "diag of the PD's damping (six numbers or one)"},
           friction_hat_parameter(), control_model_parameter()},
          [](TomlReader& t, const PlatformModel&, const std::string& where) {
            ComputedTorqueParams p;
            p.kp = vec6_or_scalar(t, "kp", p.kp);
            p.kd = vec6_or_scalar(t, "kd", p.kd);
            p.friction_hat = vec6_or_scalar(t, "friction_hat", p.friction_hat);
            p.model = read_control_model(t);
            p.validate(where);
            return std::make_shared<const ControllerSetup<ComputedTorque, ComputedTorqueParams>>(p);
          }};
}

}  // namespace stewartlab
