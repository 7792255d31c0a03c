#include "dynamics/spacecraft_plant.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "dynamics/rkf45.hpp"

namespace ttlsim::dynamics {

SpacecraftPlant::SpacecraftPlant(const PlantParameters& p, DynamicsOptions options, Integrator integrator,
                                 double dt)
    : model_(p, options), integrator_(integrator), dt_(dt) {
  if (integrator_ == Integrator::arkode) arkode_ = std::make_unique<ArkodeStepper>(dt_);
}

void SpacecraftPlant::step(const ActuationInput& act, const OrbitInput& orbit) {
  const double t = time();
  const StepInputs in = SpacecraftDynamics::step_inputs(t, act, orbit, x_);
  if (arkode_) {
    arkode_->step(model_, in, t, x_);
  } else {
    x_ = rkf45_step([&](double ts, const PlantState& xs) { return model_.derivative(in, ts, xs); }, t, x_,
                    dt_);
  }
  ++k_;
  check_state();
}

void SpacecraftPlant::check_state() const {
  // Cardan ZYX is singular at H = ±π/2; the jitter angles are ~nrad, so anything near it means the
  // loop diverged (or the initial state was wrong).
  const double h_max = 1.4;
  const bool pitch_ok = std::abs(x_(layout::sc_alpha + 1)) < h_max &&
                        std::abs(x_(layout::mosa_alpha(0) + 1)) < h_max &&
                        std::abs(x_(layout::mosa_alpha(1) + 1)) < h_max;
  if (x_.allFinite() && pitch_ok) return;
  std::ostringstream s;
  s << "plant state at t = " << time() << " s is "
    << (x_.allFinite() ? "near gimbal lock (|H| or |eta| >= 1.4 rad)" : "not finite")
    << ": spacecraft angles " << sc_alpha(x_).transpose() << " rad, MOSA angles "
    << mosa_alpha(x_, 0).transpose() << " / " << mosa_alpha(x_, 1).transpose() << " rad";
  throw NumericalError(s.str());
}

void SpacecraftPlant::reset(const PlantState& x, double t0) {
  x_ = x;
  t0_ = t0;
  k_ = 0;
}

}  // namespace ttlsim::dynamics
