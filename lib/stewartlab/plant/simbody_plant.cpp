#include "stewartlab/plant/simbody_plant.hpp"

#include <cmath>

#include "stewartlab/error.hpp"
#include "stewartlab/plant/closed_chain.hpp"
#include "stewartlab/plant/step_limit.hpp"

namespace stewartlab {

IntegratorKind parse_integrator_kind(const std::string& name) {
  for (auto kind : {IntegratorKind::runge_kutta_2, IntegratorKind::runge_kutta_3,
                    IntegratorKind::runge_kutta_merson, IntegratorKind::semi_explicit_euler_2,
                    IntegratorKind::verlet}) {
    if (name == integrator_kind_name(kind)) return kind;
  }
  throw InputError("unknown integrator '" + name +
                   "' (allowed: rk2, rk3, rk_merson, semi_explicit_euler2, verlet)");
}

const char* integrator_kind_name(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::runge_kutta_2:
      return "rk2";
    case IntegratorKind::runge_kutta_3:
      return "rk3";
    case IntegratorKind::runge_kutta_merson:
      return "rk_merson";
    case IntegratorKind::semi_explicit_euler_2:
      return "semi_explicit_euler2";
    case IntegratorKind::verlet:
      return "verlet";
  }
  return "?";
}

namespace {

std::unique_ptr<SimTK::Integrator> make_integrator(const SimTK::System& system,
                                                   const IntegratorSpec& spec) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (spec.kind) {
    case IntegratorKind::runge_kutta_2:
      integ = std::make_unique<SimTK::RungeKutta2Integrator>(system);
      break;
    case IntegratorKind::runge_kutta_3:
      integ = std::make_unique<SimTK::RungeKutta3Integrator>(system);
      break;
    case IntegratorKind::runge_kutta_merson:
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      break;
    case IntegratorKind::semi_explicit_euler_2:
      integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
      break;
    case IntegratorKind::verlet:
      integ = std::make_unique<SimTK::VerletIntegrator>(system);
      break;
  }
  integ->setAccuracy(spec.accuracy);
  integ->setConstraintTolerance(spec.constraint_tolerance);
  if (spec.fixed_step > 0.0) integ->setFixedStepSize(spec.fixed_step);
  // Steps must end exactly on control instants: the held force changes there.
  integ->setAllowInterpolation(false);
  return integ;
}

}  // namespace

struct SimbodyPlant::Impl {
  Impl(const PlatformModel& model, const PlantConditions& conditions, const IntegratorSpec& spec)
      : chain(model, conditions), spec(spec) {}

  ClosedChain chain;
  IntegratorSpec spec;
  std::unique_ptr<SimTK::Integrator> integ;
  PlantState state;
  double max_step = 0.0;  // s, the error-controlled steps' bound in use (0: none yet)
};

SimbodyPlant::SimbodyPlant(const PlatformModel& model, const PlantConditions& conditions,
                           const IntegratorSpec& integrator)
    : impl_(std::make_unique<Impl>(model, conditions, integrator)) {}

SimbodyPlant::~SimbodyPlant() = default;

void SimbodyPlant::reset(const Vec6& q, const Vec6& q_dot) {
  const SimTK::State initial = impl_->chain.assemble(q, q_dot);
  impl_->integ = make_integrator(impl_->chain.system(), impl_->spec);
  impl_->integ->initialize(initial);
  impl_->max_step = 0.0;
  impl_->chain.read(impl_->integ->getState(), impl_->state);
}

void SimbodyPlant::set_actuator_forces(const Vec6& f) {
  SimTK::State& state = impl_->integ->updAdvancedState();
  impl_->chain.set_actuator_forces(state, f);
  // Re-realize so that the integrator starts the next step from derivatives under the new force.
  impl_->chain.system().realize(state, SimTK::Stage::Acceleration);
  impl_->state.actuator_force = f;
}

void SimbodyPlant::advance_to(double t) {
  SimTK::Integrator& integ = *impl_->integ;
  // Error-controlled steps are bounded by the interval asked for (a control period): Simbody
  // sizes a step from the last one's guess, which may otherwise grow past the period and then
  // be retried at the period's length until it shrank below it (on the paper study's demo PID
  // this halves the rejected steps, 30 against 61). The bound moves only when the interval
  // really changes: the periods of a run differ by rounding, and a bound lowered by that much
  // makes Simbody reject an accurate step (a quarter of all steps in build/bench/plant_bench).
  const double interval = t - integ.getTime();
  if (impl_->spec.fixed_step == 0.0 && interval > 0.0 &&
      std::abs(interval - impl_->max_step) > 1e-6 * interval) {
    integ.setMaximumStepSize(interval);
    impl_->max_step = interval;
  }
  // stepTo returns after this many steps (ReachedStepLimit): advance_to then ends the run.
  integ.setInternalStepLimit(static_cast<int>(plant_step_limit(interval)));
  try {
    while (integ.getTime() < t - 1e-12) {
      const auto status = integ.stepTo(t);
      if (status == SimTK::Integrator::ReachedStepLimit) {
        throw PlantStepLimit(step_limit_message(integ.getTime(), interval));
      }
      if (status == SimTK::Integrator::EndOfSimulation || integ.isSimulationOver()) {
        throw std::runtime_error(
            "the Simbody integrator stopped at t = " + std::to_string(integ.getTime()) +
            " s: " + SimTK::Integrator::getTerminationReasonString(integ.getTerminationReason()));
      }
    }
  } catch (const std::exception&) {
    // state() becomes the last state reached, so that the caller can tell whether the motion had
    // already left the platform's range (a leg far out of its stroke) when the integration
    // failed. The failure reported stays the integrator's.
    try {
      impl_->chain.read(integ.getState(), impl_->state);
    } catch (const std::exception&) {
    }
    throw;
  }
  impl_->chain.read(integ.getState(), impl_->state);
}

const PlantState& SimbodyPlant::state() const { return impl_->state; }

Vec6 SimbodyPlant::static_forces(const Vec6& q) const { return impl_->chain.static_forces(q); }

Mat6 SimbodyPlant::task_inertia(const Vec6& q) const { return impl_->chain.task_inertia(q); }

}  // namespace stewartlab
