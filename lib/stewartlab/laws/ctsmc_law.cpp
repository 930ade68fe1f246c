// The continuous TSMC of [15] (control/ctsmc.hpp) as a study law. It has no Theorem-1 bound:
// the bound depends on the unknown uncertainty (Remark 11).
#include "stewartlab/control/ctsmc.hpp"
#include "stewartlab/config/toml_vec6.hpp"
#include "stewartlab/laws/builtin_laws.hpp"
#include "stewartlab/laws/shared_law_tables.hpp"

namespace stewartlab {

LawEntry ctsmc_law() {
  std::vector<LawParameter> parameters = tsm_gains_parameters();
  parameters.push_back(friction_hat_parameter());
  parameters.push_back(control_model_parameter());
  return {"ctsmc", "the continuous TSMC of [15], eq. (13): eq. (11) without the robust term",
          std::move(parameters), [](TomlReader& t, const PlatformModel&, const std::string& where) {
            CtsmcParams p;
            p.tsm = read_tsm_gains(t);
            p.friction_hat = vec6_or_scalar(t, "friction_hat", p.friction_hat);
            p.model = read_control_model(t);
            p.validate(where);
            return std::make_shared<const ControllerSetup<Ctsmc, CtsmcParams>>(p);
          }};
}

}  // namespace stewartlab
