#pragma once
// Physical and mission constants, SI units. Sources: LISA Constants 2.0 and the paper (App. A).

namespace ttlsim::constants {

inline constexpr double c = 299792458.0;         // speed of light [m/s], exact (SI)
inline constexpr double nu0 = 2.816e14;          // central laser frequency [Hz], paper Methods: TTL
inline constexpr double au = 149597870700.0;     // astronomical unit [m], IAU 2012 B2
inline constexpr double gm_sun = 1.32712440e20;  // heliocentric gravitational constant [m^3/s^2]
inline constexpr double sun_schwarzschild = 2.0 * gm_sun / (c * c);  // 2GM/c^2 ≈ 2953.25 m
inline constexpr double arm_length = 2.5e9;                          // nominal LISA arm length [m]
inline constexpr double sidereal_year = 365.256363004 * 86400.0;     // [s], IERS
inline constexpr double pi = 3.14159265358979323846;

inline constexpr double fs_physics = 16.0;  // closed-loop physics rate [Hz], paper App. A
inline constexpr double fs_output = 4.0;    // ADC output rate [Hz], paper App. A

}  // namespace ttlsim::constants
