#include "dynamics/arkode_stepper.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <string>

#include "core/error.hpp"

namespace ttlsim::dynamics {

struct ArkodeStepper::Impl {
  const SpacecraftDynamics* model = nullptr;
  const StepInputs* inputs = nullptr;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
    const auto* self = static_cast<const Impl*>(user_data);
    const Eigen::Map<const PlantState> x(N_VGetArrayPointer(y));
    Eigen::Map<PlantState>(N_VGetArrayPointer(ydot)) = self->model->derivative(*self->inputs, t, x);
    return 0;
  }
};

namespace {
void check(int flag, const char* call) {
  if (flag < 0)
    throw NumericalError(std::string("ARKODE ") + call + " failed with flag " + std::to_string(flag));
}
}  // namespace

ArkodeStepper::ArkodeStepper(double h) : impl_(std::make_unique<Impl>()), h_(h) {
  Impl& m = *impl_;
  check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(n_state, m.ctx);
  if (!m.y) throw NumericalError("ARKODE N_VNew_Serial failed");
  N_VConst(0.0, m.y);
  m.mem = ERKStepCreate(&Impl::rhs, 0.0, m.y, m.ctx);
  if (!m.mem) throw NumericalError("ARKODE ERKStepCreate failed");
  check(ERKStepSetUserData(m.mem, &m), "ERKStepSetUserData");
  check(ERKStepSetTableNum(m.mem, ARKODE_FEHLBERG_6_4_5), "ERKStepSetTableNum");
  check(ERKStepSetFixedStep(m.mem, h), "ERKStepSetFixedStep");
}

ArkodeStepper::~ArkodeStepper() {
  ERKStepFree(&impl_->mem);
  N_VDestroy(impl_->y);
  SUNContext_Free(&impl_->ctx);
}

void ArkodeStepper::step(const SpacecraftDynamics& model, const StepInputs& in, double t, PlantState& x) {
  Impl& m = *impl_;
  m.model = &model;
  m.inputs = &in;
  Eigen::Map<PlantState>(N_VGetArrayPointer(m.y)) = x;
  check(ERKStepReset(m.mem, t, m.y), "ERKStepReset");
  realtype t_ret = t;
  check(ERKStepEvolve(m.mem, t + h_, m.y, &t_ret, ARK_ONE_STEP), "ERKStepEvolve");
  if (t_ret != t + h_)
    throw NumericalError("ARKODE took a step to t = " + std::to_string(t_ret) + " instead of " +
                         std::to_string(t + h_));
  x = Eigen::Map<const PlantState>(N_VGetArrayPointer(m.y));
  m.model = nullptr;
  m.inputs = nullptr;
}

long ArkodeStepper::rhs_evaluations() const {
  long n = 0;
  check(ERKStepGetNumRhsEvals(impl_->mem, &n), "ERKStepGetNumRhsEvals");
  return n;
}

}  // namespace ttlsim::dynamics
