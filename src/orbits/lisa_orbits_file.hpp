#pragma once
// LISA Orbits HDF5 files, layout v2+ (LISA Orbits `write_orbit_file`):
// root attributes t0 [s], dt [s], size, version, generator; float64 datasets on t_k = t0 + k·dt:
// tcb/x, tcb/v, tcb/a (size, 3, 3) [m, m/s, m/s²] for (time, spacecraft, xyz), tcb/ltt [s] and
// tcb/d_ltt [s/s] (size, 6) in the file link order [12, 23, 31, 13, 32, 21].
//
// Interpolation (docs/physics-model/orbits.md): positions by quintic Hermite pieces through the
// stored x, v, a (C², exact at the samples; v and a are the derivatives of the same pieces), light
// travel times by cubic Hermite pieces through ltt and d_ltt (C¹; τ̇ is the derivative of τ's piece).
#include <optional>
#include <string>

#include "io/hdf5_file.hpp"
#include "orbits/orbits.hpp"
#include "orbits/piecewise_poly.hpp"

namespace ttlsim::orbits {

class LisaOrbitsFile final : public Orbits {
 public:
  // The simulation time of sample k is t0 + k·dt − epoch; the default epoch is the file's t0, so
  // simulation time 0 is the file's first sample (the paper's t0 = 0 s, App. A).
  explicit LisaOrbitsFile(const std::string& path, std::optional<double> epoch = std::nullopt);
  // From a file opened elsewhere (e.g. from bytes read at plan time: io::File::open_image).
  explicit LisaOrbitsFile(const io::File& f, std::optional<double> epoch = std::nullopt);

  double t_begin() const override { return t_first_; }
  double t_end() const override { return t_last_; }
  Vec3 position(int sc, double t) const override { return state(sc, t).x; }
  Vec3 velocity(int sc, double t) const override { return state(sc, t).v; }
  Vec3 acceleration(int sc, double t) const override { return state(sc, t).a; }
  State state(int sc, double t) const override;
  double ltt(Mosa link, double t) const override;
  double ltt_rate(Mosa link, double t) const override;
  LinkSeries link_series(const TimeGrid& grid) const override;
  std::string description() const override { return "LISA Orbits file '" + path_ + "'"; }

  double file_t0() const { return file_t0_; }  // the file's t0 attribute [s]
  double dt() const { return dt_; }
  std::size_t size() const { return size_; }

 private:
  std::string path_;
  double file_t0_ = 0.0, dt_ = 0.0, t_first_ = 0.0, t_last_ = 0.0;
  std::size_t size_ = 0;
  PiecewisePoly x_;    // 9 components: 3·(sc − 1) + xyz
  PiecewisePoly ltt_;  // 6 components, paper link order
};

// Sample `orbits` on `grid` and write a LISA Orbits v2 layout file (the TCB datasets above plus
// tcb/n, the unit vectors from emitter to receiver (size, 6, 3)); t0 = grid.t0. The proper-time
// datasets (tps/…, ppr) are not written: ttlsim does not model spacecraft proper time.
void write_lisa_orbits_file(const Orbits& orbits, const std::string& path, const TimeGrid& grid);

}  // namespace ttlsim::orbits
