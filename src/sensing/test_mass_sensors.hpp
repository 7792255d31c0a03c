#pragma once
// Local test-mass sensing (paper App. A, Table "noises"): the test-mass interferometer (IFO) and the
// gravitational reference sensor (GRS) of each MOSA, read in the MOSA frame H_i.
//   x^H = T_HiB·x_i^B, the TM position relative to its housing centre;
//   IFO x: x^H·e_x (along the MOSA's sensitive axis, the telescope axis); GRS x, y, z: x^H.
// TM rotations are ideally suspended (each TM keeps its housing's attitude, dynamics/plant_state.hpp),
// so the angular readouts (IFO η, φ; GRS θ) carry their noise only.
// Noise samples are passed in by the caller (white, σ = ASD·√(fs/2), see sensing/dws.hpp).
#include <cstddef>

#include "dynamics/plant_state.hpp"
#include "dynamics/rotations.hpp"

namespace ttlsim::sensing {

struct TestMassReadout {
  double ifo_x = 0.0;                           // [m]
  double ifo_eta = 0.0;                         // [rad]
  double ifo_phi = 0.0;                         // [rad]
  dynamics::Vec3 grs = dynamics::Vec3::Zero();  // x, y, z [m]
  double grs_theta = 0.0;                       // [rad]
};

// Noise samples of one MOSA's TM sensors at one instant (same fields and units as the readout).
using TestMassNoise = TestMassReadout;

// Readout of the TM sensors of MOSA `local` (0 left, 1 right) with breathing angle φ_b.
TestMassReadout test_mass_readout(const dynamics::PlantState& x, std::size_t local, double breathing_angle,
                                  const TestMassNoise& noise = {});

}  // namespace ttlsim::sensing
