#pragma once
// One DFACS loop at run time (paper Methods: Control and Actuation): the controller sees the
// sensor combination input_matrix·raw, compared with the guidance reference (maneuvers inject
// their signals there), and its command passes through the actuation dynamics to the physical
// forces or torques. Actuation noise is added by the closed loop (closedloop/) through
// noise_matrix(), so the same matrices serve the simulation and the linear analysis.
#include <Eigen/Core>

#include "control/dfacs_config.hpp"
#include "control/state_space.hpp"

namespace ttlsim::control {

class Loop {
 public:
  explicit Loop(const LoopConfig& cfg);

  LoopId id() const { return id_; }
  Eigen::Index n_axes() const { return input_matrix_.rows(); }
  Eigen::Index n_raw() const { return input_matrix_.cols(); }
  Eigen::Index n_outputs() const { return output_matrix_.rows(); }
  const Eigen::MatrixXd& noise_matrix() const { return noise_matrix_; }
  // output += noise_matrix()·noise, with the bits of the dense product (SparseRows).
  void add_noise(const Eigen::Ref<const Eigen::VectorXd>& noise, Eigen::Ref<Eigen::VectorXd> output) const;

  // One 1/fs step: raw sensor vector and guidance (n_axes, the reference of each axis) →
  // physical output (noise-free). The actuation block makes the output depend on earlier inputs
  // only when it has no feed-through (the designed one-step delay).
  void step(const Eigen::Ref<const Eigen::VectorXd>& raw, const Eigen::Ref<const Eigen::VectorXd>& guidance,
            Eigen::Ref<Eigen::VectorXd> output);
  // Guidance zero.
  void step(const Eigen::Ref<const Eigen::VectorXd>& raw, Eigen::Ref<Eigen::VectorXd> output);

  void reset();
  // input_matrix, controller, actuation and output_matrix in series, input (raw, guidance): the
  // block that step() advances (its state = controller states, then actuation states).
  const StateSpace& block() const { return combined_; }

 private:
  LoopId id_;
  Eigen::MatrixXd input_matrix_, output_matrix_, noise_matrix_;
  SparseRows noise_rows_;
  StateSpace combined_;
  Eigen::VectorXd in_, zero_guidance_;
};

// The four loops of one spacecraft.
struct Dfacs {
  explicit Dfacs(const DfacsConfig& cfg);
  Loop attitude, mosa, drag_free, suspension;
  void reset();
};

}  // namespace ttlsim::control
