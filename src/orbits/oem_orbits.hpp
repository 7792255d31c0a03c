#pragma once
// CCSDS Orbit Ephemeris Message (OEM 2.0, CCSDS 502.0-B-2) reader and orbits built from three OEM
// files, one per spacecraft — the ESA trailing orbits of the paper (App. A). Units in OEM files are
// fixed by the standard: km, km/s, km/s²; they are converted to SI here.
//
// Time: epochs are read in the file's TIME_SYSTEM, which must be TCB (the ESA files are), as
// seconds since a reference epoch in the same scale; the default reference is the files'
// START_TIME 2036-12-09T00:00:29.327664 TCB, the paper's t0 = 0 s (App. A gives it as
// UNIX 2112393530.8167093, i.e. 2036-12-08T23:58:50.8167 UTC; TCB − UTC = 98.511 s then).
// Frame: the files are Sun-centred EME2000; by default positions are rotated to ecliptic axes
// (obliquity ε = 84381.406″, IAU 2006) like the Keplerian orbits; OemFrame::file keeps EME2000.
// Interpolation: degree-7 Lagrange through the 8 position samples around t, differentiated for
// velocity and acceleration (docs/physics-model/orbits.md explains why not the file's velocities).
#include <array>
#include <string>
#include <vector>

#include "orbits/geometric_ltt.hpp"
#include "orbits/piecewise_poly.hpp"

namespace ttlsim::orbits {

// One OEM file, all segments concatenated, SI units, times relative to the reference epoch.
struct OemEphemeris {
  std::string path;
  std::string object_name, center_name, ref_frame, time_system, interpolation;
  int interpolation_degree = 0;
  std::vector<double> t;      // [s] since the reference epoch, in the file's time scale
  std::vector<Vec3> x, v, a;  // [m], [m/s], [m/s²] (a empty if the file has no accelerations)
};

inline constexpr const char* paper_t0_tcb = "2036-12-09T00:00:29.327664";

// Calendar epoch "YYYY-MM-DDThh:mm:ss[.f]" or "YYYY-DDDThh:mm:ss[.f]" → seconds since `reference`
// (same format, same time scale; days of 86400 s — right for TCB/TDB/TT, which have no leap seconds).
double seconds_between(const std::string& reference, const std::string& epoch);

// Parse an OEM file; InputError naming the file, line and key on malformed content.
OemEphemeris read_oem(const std::string& path, const std::string& reference_epoch = paper_t0_tcb);
// The bytes of an OEM file, and the parse of such bytes read elsewhere (`path` names them in messages).
std::string read_oem_text(const std::string& path);
OemEphemeris parse_oem(const std::string& text, const std::string& path,
                       const std::string& reference_epoch = paper_t0_tcb);

enum class OemFrame { ecliptic, file };

struct OemOptions {
  bool shapiro = false;
  OemFrame frame = OemFrame::ecliptic;
  std::size_t lagrange_points = 8;  // degree 7, as the files' INTERPOLATION_DEGREE
};

class OemOrbits final : public GeometricLtt {
 public:
  // Ephemerides of spacecraft 1, 2, 3 (each needs TCB, centre SUN, frame EME2000 or ICRF).
  OemOrbits(std::array<OemEphemeris, 3> eph, const OemOptions& options = {});
  static OemOrbits from_files(const std::array<std::string, 3>& paths, const OemOptions& options = {},
                              const std::string& reference_epoch = paper_t0_tcb);
  // From the files' content read elsewhere; names label them (description(), messages).
  static OemOrbits from_texts(const std::array<std::string, 3>& texts,
                              const std::array<std::string, 3>& names, const OemOptions& options = {},
                              const std::string& reference_epoch = paper_t0_tcb);

  double t_begin() const override { return t_begin_; }
  double t_end() const override { return t_end_; }
  Vec3 position(int sc, double t) const override { return state(sc, t).x; }
  Vec3 velocity(int sc, double t) const override { return state(sc, t).v; }
  Vec3 acceleration(int sc, double t) const override { return state(sc, t).a; }
  State state(int sc, double t) const override;
  std::string description() const override;

  const OemEphemeris& ephemeris(int sc) const { return eph_.sc(sc); }
  // Rotation applied to the file's vectors (identity for OemFrame::file).
  const Mat3& rotation() const { return rot_; }

  // Emission times may precede t_begin by up to this margin (edge polynomial extrapolated) [s].
  static constexpr double emission_margin = 100.0;

 protected:
  State light_time_state(int sc, double t) const override;  // x and v only

 private:
  State eval(int sc, double t) const;
  PerSc<OemEphemeris> eph_;
  PerSc<PiecewisePoly> poly_;
  Mat3 rot_ = Mat3::Identity();
  double t_begin_ = 0.0, t_end_ = 0.0;
};

}  // namespace ttlsim::orbits
