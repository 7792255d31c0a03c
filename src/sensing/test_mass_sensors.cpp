#include "sensing/test_mass_sensors.hpp"

#include "dynamics/frames.hpp"

namespace ttlsim::sensing {

TestMassReadout test_mass_readout(const dynamics::PlantState& x, std::size_t local, double breathing_angle,
                                  const TestMassNoise& noise) {
  const dynamics::Mat3 t_hb =
      dynamics::T_HB(dynamics::mosa_alpha(x, local), dynamics::half_breathing_angle(local, breathing_angle));
  const dynamics::Vec3 x_h = t_hb * dynamics::tm_position(x, local);
  TestMassReadout r;
  r.ifo_x = x_h(0) + noise.ifo_x;
  r.ifo_eta = noise.ifo_eta;
  r.ifo_phi = noise.ifo_phi;
  r.grs = x_h + noise.grs;
  r.grs_theta = noise.grs_theta;
  return r;
}

}  // namespace ttlsim::sensing
