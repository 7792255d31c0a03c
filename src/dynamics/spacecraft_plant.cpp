#include "dynamics/spacecraft_plant.hpp"

#include "dynamics/rkf45.hpp"

namespace ttlsim::dynamics {

SpacecraftPlant::SpacecraftPlant(const PlantParameters& p, DynamicsOptions options, Integrator integrator,
                                 double dt)
    : model_(p, options), integrator_(integrator), dt_(dt) {
  if (integrator_ == Integrator::arkode) arkode_ = std::make_unique<ArkodeStepper>(model_, dt_);
}

void SpacecraftPlant::step(const ActuationInput& act, const OrbitInput& orbit) {
  const double t = time();
  const StepInputs in = SpacecraftDynamics::step_inputs(t, act, orbit, x_);
  if (arkode_) {
    arkode_->step(in, t, x_);
  } else {
    x_ = rkf45_step([&](double ts, const PlantState& xs) { return model_.derivative(in, ts, xs); }, t, x_,
                    dt_);
  }
  ++k_;
}

void SpacecraftPlant::reset(const PlantState& x, double t0) {
  x_ = x;
  t0_ = t0;
  k_ = 0;
}

}  // namespace ttlsim::dynamics
