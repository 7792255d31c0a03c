#include "control/loop.hpp"

#include <stdexcept>
#include <string>

namespace ttlsim::control {

Loop::Loop(const LoopConfig& cfg)
    : id_(cfg.id),
      input_matrix_(cfg.input_matrix),
      output_matrix_(cfg.output_matrix),
      noise_matrix_(cfg.noise_matrix),
      noise_rows_(cfg.noise_matrix),
      in_(cfg.input_matrix.cols() + cfg.input_matrix.rows()),
      zero_guidance_(Eigen::VectorXd::Zero(cfg.input_matrix.rows())) {
  Eigen::MatrixXd error(n_axes(), n_raw() + n_axes());  // e = guidance − input_matrix·raw
  error << -input_matrix_, Eigen::MatrixXd::Identity(n_axes(), n_axes());
  combined_ = series(series(StateSpace::gain(error), cfg.controller),
                     series(cfg.actuation, StateSpace::gain(output_matrix_)));
}

void Loop::step(const Eigen::Ref<const Eigen::VectorXd>& raw,
                const Eigen::Ref<const Eigen::VectorXd>& guidance, Eigen::Ref<Eigen::VectorXd> output) {
  if (raw.size() != n_raw() || guidance.size() != n_axes() || output.size() != n_outputs())
    throw std::invalid_argument(std::string("Loop ") + loop_name(id_) + ": wrong vector sizes");
  in_.head(n_raw()) = raw;
  in_.tail(n_axes()) = guidance;
  combined_.step(in_, output);
}

void Loop::step(const Eigen::Ref<const Eigen::VectorXd>& raw, Eigen::Ref<Eigen::VectorXd> output) {
  step(raw, zero_guidance_, output);
}

void Loop::add_noise(const Eigen::Ref<const Eigen::VectorXd>& noise,
                     Eigen::Ref<Eigen::VectorXd> output) const {
  if (noise.size() != noise_matrix_.cols() || output.size() != n_outputs() || noise.innerStride() != 1 ||
      output.innerStride() != 1)
    throw std::invalid_argument(std::string("Loop ") + loop_name(id_) + ": wrong noise or output size");
  noise_rows_.add(noise.data(), output.data());
}

void Loop::reset() { combined_.reset(); }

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
