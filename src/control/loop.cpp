#include "control/loop.hpp"

#include <stdexcept>
#include <string>

namespace ttlsim::control {

Loop::Loop(const LoopConfig& cfg)
    : id_(cfg.id),
      input_matrix_(cfg.input_matrix),
      output_matrix_(cfg.output_matrix),
      noise_matrix_(cfg.noise_matrix),
      controller_(cfg.controller),
      actuation_(cfg.actuation),
      error_(cfg.input_matrix.rows()),
      command_(cfg.controller.n_outputs()),
      actuated_(cfg.actuation.n_outputs()),
      zero_guidance_(Eigen::VectorXd::Zero(cfg.input_matrix.rows())) {
  controller_.reset();
  actuation_.reset();
}

void Loop::step(const Eigen::Ref<const Eigen::VectorXd>& raw,
                const Eigen::Ref<const Eigen::VectorXd>& guidance, Eigen::Ref<Eigen::VectorXd> output) {
  if (raw.size() != n_raw() || guidance.size() != n_axes() || output.size() != n_outputs())
    throw std::invalid_argument(std::string("Loop ") + loop_name(id_) + ": wrong vector sizes");
  error_.noalias() = guidance - input_matrix_ * raw;
  controller_.step(error_, command_);
  actuation_.step(command_, actuated_);
  output.noalias() = output_matrix_ * actuated_;
}

void Loop::step(const Eigen::Ref<const Eigen::VectorXd>& raw, Eigen::Ref<Eigen::VectorXd> output) {
  step(raw, zero_guidance_, output);
}

void Loop::reset() {
  controller_.reset();
  actuation_.reset();
}

Dfacs::Dfacs(const DfacsConfig& cfg)
    : attitude(cfg.loop(LoopId::attitude)),
      mosa(cfg.loop(LoopId::mosa)),
      drag_free(cfg.loop(LoopId::drag_free)),
      suspension(cfg.loop(LoopId::suspension)) {}

void Dfacs::reset() {
  attitude.reset();
  mosa.reset();
  drag_free.reset();
  suspension.reset();
}

}  // namespace ttlsim::control
