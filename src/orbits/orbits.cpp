#include "orbits/orbits.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "orbits/vector_jet.hpp"

namespace ttlsim::orbits {
namespace {

// The axes of O_i and their first two derivatives (header of orbits.hpp for the conventions).
struct FrameJet {
  VecJet x, y, z;
};

FrameJet frame_jet(const Orbits& o, int sc, double t) {
  const Mosa left = mosa_on(sc, 0), right = mosa_on(sc, 1);
  const VecJet xi = jet_of(o.state(sc, t));
  const VecJet n_left = normalized(jet_of(o.state(remote_sc_of(left), t)) - xi);
  const VecJet n_right = normalized(jet_of(o.state(remote_sc_of(right), t)) - xi);
  FrameJet f;
  f.x = normalized(n_left + n_right);  // bisector
  f.y = normalized(n_left - n_right);  // towards the left arm, ⊥ x since |n_left| = |n_right|
  f.z = cross(f.x, f.y);               // normal to the constellation plane
  return f;
}

std::string range_str(double a, double b) {
  std::ostringstream os;
  os.precision(12);
  os << "[" << a << ", " << b << "] s";
  return os.str();
}

}  // namespace

State Orbits::state(int sc, double t) const {
  return {position(sc, t), velocity(sc, t), acceleration(sc, t)};
}

void Orbits::check_time(double t, const char* what) const {
  if (!(t >= t_begin() && t <= t_end())) {
    std::ostringstream os;
    os.precision(12);
    os << description() << ": " << what << " requested at t = " << t << " s, outside the valid range "
       << range_str(t_begin(), t_end());
    throw InputError(os.str());
  }
}

void Orbits::require_range(double t0, double t1) const {
  if (!(t0 >= t_begin() && t1 <= t_end()))
    throw InputError(description() + ": valid time range " + range_str(t_begin(), t_end()) +
                     " does not cover the requested " + range_str(t0, t1));
}

Vec3 Orbits::arm_direction(Mosa m, double t) const {
  return (position(remote_sc_of(m), t) - position(sc_of(m), t)).normalized();
}

double Orbits::breathing_angle(int sc, double t) const {
  const Vec3 a = arm_direction(mosa_on(sc, 0), t), b = arm_direction(mosa_on(sc, 1), t);
  // atan2(|a×b|, a·b) keeps full precision at every angle (acos loses digits near 0 and π).
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Mat3 Orbits::frame_O(int sc, double t) const {
  const FrameJet f = frame_jet(*this, sc, t);
  Mat3 T;
  T.row(0) = f.x.v.transpose();
  T.row(1) = f.y.v.transpose();
  T.row(2) = f.z.v.transpose();
  return T;
}

// For an orthonormal triad e_k with ė_k = ω × e_k: Σ e_k × ė_k = 2ω, and ω̇ = ½ Σ e_k × ë_k
// (the ė_k × ė_k terms vanish).
Vec3 Orbits::omega_OJ(int sc, double t) const {
  const FrameJet f = frame_jet(*this, sc, t);
  return 0.5 * (f.x.v.cross(f.x.d) + f.y.v.cross(f.y.d) + f.z.v.cross(f.z.d));
}

Vec3 Orbits::omega_dot_OJ(int sc, double t) const {
  const FrameJet f = frame_jet(*this, sc, t);
  return 0.5 * (f.x.v.cross(f.x.dd) + f.y.v.cross(f.y.dd) + f.z.v.cross(f.z.dd));
}

LinkSeries Orbits::link_series(const TimeGrid& grid) const {
  require_range(grid.t0, grid.t_end());
  LinkSeries out;
  for (Mosa m : all_mosas) {
    out.ltt[m].resize(grid.size);
    out.ltt_rate[m].resize(grid.size);
    for (std::size_t k = 0; k < grid.size; ++k) {
      out.ltt[m][k] = ltt(m, grid.time(k));
      out.ltt_rate[m][k] = ltt_rate(m, grid.time(k));
    }
  }
  return out;
}

PerSc<std::vector<double>> Orbits::breathing_angles(const TimeGrid& grid) const {
  require_range(grid.t0, grid.t_end());
  PerSc<std::vector<double>> out;
  for (auto& v : out) v.resize(grid.size);
  for (std::size_t k = 0; k < grid.size; ++k) {
    const double t = grid.time(k);
    PerSc<Vec3> x;
    for (int i = 1; i <= 3; ++i) x.sc(i) = position(i, t);
    for (int i = 1; i <= 3; ++i) {
      const Vec3 a = (x.sc(remote_sc_of(mosa_on(i, 0))) - x.sc(i)).normalized();
      const Vec3 b = (x.sc(remote_sc_of(mosa_on(i, 1))) - x.sc(i)).normalized();
      out.sc(i)[k] = std::atan2(a.cross(b).norm(), a.dot(b));
    }
  }
  return out;
}

}  // namespace ttlsim::orbits
