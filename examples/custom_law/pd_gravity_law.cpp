// A PD with gravity compensation in task space, as a stewartlab law: the whole law in one file.
//   f = J^-T (G0(q') - Kp e' - Kd e_dot') + f_hat_f,   e' = q' - q^d,  e_dot' = q_dot' - q_dot^d
// NominalFeedforward gives J^-T (M0 r_dot + C0 r + G0 + u) + f_hat_f; with r = r_dot = 0 that is
// gravity compensation plus the PD's task-space force u.
#include <stewartlab/control/nominal_feedforward.hpp>
#include <stewartlab/control/parameter_checks.hpp>
#include <stewartlab/laws/law_registry.hpp>

namespace {

using namespace stewartlab;

struct PdGravityParams {
  Vec6 kp = Vec6::Constant(1e6);              // N/m (N m/rad for the angles)
  Vec6 kd = Vec6::Constant(6e4);              // N s/m (N m s/rad)
  Vec6 friction_hat = Vec6::Constant(900.0);  // N per leg

  void validate(const std::string& where) const {
    require_positive(where, "kp", kp);
    require_non_negative(where, "kd", kd);
    require_non_negative(where, "friction_hat", friction_hat);
  }
};

class PdGravity final : public Controller {
 public:
  PdGravity(const PlatformModel& model, const PdGravityParams& params)
      : p_(params), feedforward_(model) {}

  ControlOutput compute(const Measurement& m, const Reference& ref, double) override {
    feedforward_.evaluate(m);
    const Vec6 u = -p_.kp.cwiseProduct(m.q - ref.q) - p_.kd.cwiseProduct(m.q_dot - ref.q_dot);
    return {feedforward_.leg_forces(Vec6::Zero(), Vec6::Zero(), u, p_.friction_hat), Vec6::Zero()};
  }

 private:
  PdGravityParams p_;
  NominalFeedforward feedforward_;
};

// Registered when the program starts, under the name studies use: law = "pd_gravity".
const LawRegistrar registrar{
    LawEntry{"pd_gravity",
             "task-space PD with gravity compensation (examples/custom_law)",
             {{"kp", "N/m", "diag of the PD's stiffness (six numbers or one)"},
              {"kd", "N s/m", "diag of the PD's damping (six numbers or one)"},
              {"friction_hat", "N", "nominal Coulomb friction per leg (six numbers or one)"}},
             [](TomlReader& t, const PlatformModel&, const std::string& where) {
               PdGravityParams p;
               p.kp = vec6_or_scalar(t, "kp", p.kp);
               p.kd = vec6_or_scalar(t, "kd", p.kd);
               p.friction_hat = vec6_or_scalar(t, "friction_hat", p.friction_hat);
               p.validate(where);
               return std::make_shared<const ControllerSetup<PdGravity, PdGravityParams>>(p);
             }}};

}  // namespace
