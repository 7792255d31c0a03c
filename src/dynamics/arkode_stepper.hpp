#pragma once
// The reference integrator: SUNDIALS ARKODE ERKStep with the Fehlberg 6(4)5 table
// (ARKODE_FEHLBERG_6_4_5, propagating the 5th-order solution) at a fixed step (paper App. A: RKF45).
//
// Held-input pitfall: ERKStep starts each step from the derivative it stored at the
// end of the previous one, i.e. computed with the previous step's inputs. step() therefore calls
// ERKStepReset before every step, so the first stage is evaluated with the inputs of this step.
#include <memory>

#include "dynamics/spacecraft_dynamics.hpp"

namespace ttlsim::dynamics {

class ArkodeStepper {
 public:
  explicit ArkodeStepper(double h);
  ~ArkodeStepper();
  ArkodeStepper(const ArkodeStepper&) = delete;
  ArkodeStepper& operator=(const ArkodeStepper&) = delete;

  // Advances x from t to t + h under `model` with the inputs `in` held; throws NumericalError on
  // failure. The model is passed per step (not stored), so the owner may be moved freely.
  void step(const SpacecraftDynamics& model, const StepInputs& in, double t, PlantState& x);
  // Number of right-hand-side evaluations so far: 7 per step (the 6 stages, plus the derivative
  // ERKStep evaluates at the end of each step for its interpolant, which the next reset discards).
  long rhs_evaluations() const;
  double step_size() const { return h_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double h_;
};

}  // namespace ttlsim::dynamics
