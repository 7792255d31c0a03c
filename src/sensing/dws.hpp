#pragma once
// Differential wavefront sensing of the inter-spacecraft interferometer (paper: Methods: Sensing,
// Methods: Control). For MOSA i (local 0 = left "1", 1 = right "2") with the pointing
// T_i = T_z(φ_b^±)[T_x(Θ)T_y(H)T_z(Φ)]ᵀ[T_y(η_i)T_z(φ_b^± + φ_i)]ᵀ and v = T_i·e_x:
//   η_i^dws = −asin(v·e_z) + w^η_i,  φ_i^dws = atan2(v·e_y, v·e_x) + w^φ_i   (Eqs. dws-nonlin-eta/phi)
// The readout noises w are samples passed in by the caller (white, σ = ASD·√(fs/2)).
#include <array>
#include <cstddef>

#include "dynamics/plant_state.hpp"
#include "dynamics/rotations.hpp"

namespace ttlsim::sensing {

using dynamics::Mat3;
using dynamics::Vec3;

struct DwsAngles {
  double eta = 0.0;  // [rad]
  double phi = 0.0;  // [rad]
};

// v = T_i·e_x, evaluated without cancellation: each rotation is split as 1 + D with D holding
// sin a and cos a − 1 = −2 sin²(a/2), and the breathing rotation acts on the small part only
// (T_z(φ_b) M T_z(φ_b)ᵀ), so v's small components carry relative, not absolute, rounding. The
// result is the paper's matrix product (dynamics::pointing_transform) to rounding; evaluating that
// product literally leaves ~1e-16 rad of cancellation error in φ, which would mask the ε² behaviour
// of the non-linearity at ε ~ 1e-8 rad.
Vec3 pointing_direction(const Vec3& alpha_sc, double eta_i, double phi_i, double half_breathing);

// Eqs. (dws-nonlin-eta), (dws-nonlin-phi) without the noise, from the spacecraft angles (Θ, H, Φ),
// the MOSA jitter angles (η_i, φ_i) and φ_b^±. MOSA roll θ_i does not change T_i·e_x.
DwsAngles dws_nonlinear(const Vec3& alpha_sc, double eta_i, double phi_i, double half_breathing);

// Eqs. (dws-approx-eta1…phi2): η_i + H cos φ_b^± − Θ sin φ_b^±, Φ + φ_i (no noise).
DwsAngles dws_first_order(const Vec3& alpha_sc, double eta_i, double phi_i, double half_breathing);

// The four DWS outputs of one spacecraft (MOSA local 0 and 1) with readout noise, and the same
// angles without it (the closed loop's noise-free outputs reuse them).
struct DwsReadout {
  std::array<DwsAngles, 2> mosa;
  std::array<DwsAngles, 2> truth;
};

// Readout noise samples of one spacecraft at one instant [rad].
struct DwsNoise {
  std::array<DwsAngles, 2> mosa;
};

// Full non-linear DWS of both MOSAs of a spacecraft from the plant state and the breathing angle φ_b
// at this instant (time-varying, from orbits/), plus the readout noise samples.
DwsReadout dws_readout(const dynamics::PlantState& x, double breathing_angle, const DwsNoise& noise = {});

// Time derivatives (η̇_i^dws, φ̇_i^dws) of the noise-free DWS angles of MOSA `local` from the state's
// rates (the frequency representation of Methods: Closed-Loop Simulation; the "total MOSA angle
// rates" of the TTL term): v̇ = T_z(φ_b^±) T_OB (ω_B/O × T_BHi e_x + T_BHi (ω_Hi/B × e_x)), then
// η̇ = −v̇_z/√(1 − v_z²), φ̇ = (v_x v̇_y − v_y v̇_x)/(v_x² + v_y²). The breathing rate φ̇_b is not
// included (it enters only multiplied by the jitter angles, ≲ 1e-17 rad/s).
DwsAngles dws_rates(const dynamics::PlantState& x, std::size_t local, double breathing_angle);
// The same with T_BO(sc_alpha(x)) given (shared by both MOSAs of a step).
DwsAngles dws_rates(const dynamics::PlantState& x, std::size_t local, double breathing_angle,
                    const Mat3& t_bo);

// What the DFACS receives (Methods: Control, Eqs. dws-control-sc-angles): the first-order
// combinations of the measured DWS angles.
struct DwsControlInputs {
  double theta = 0.0;     // Θ^dws = η_2^dws − η_1^dws
  double eta = 0.0;       // H^dws = (η_1^dws + η_2^dws)/√3
  double phi = 0.0;       // Φ^dws = (φ_1^dws + φ_2^dws)/2
  double phi_diff = 0.0;  // φ_1^dws − φ_2^dws (MOSA actuation)
};

DwsControlInputs controller_combinations(const DwsReadout& r);

// Standard deviation of white noise of one-sided ASD `asd` sampled at `fs`: asd·√(fs/2).
double white_sigma(double asd, double fs);

}  // namespace ttlsim::sensing
