#include "orbits/geometric_ltt.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace ttlsim::orbits {
namespace {
constexpr double c = constants::c;
// Each iteration gains a factor |v|/c ≈ 1e-4. Heliocentric positions are rounded to ulp(1 au) ≈
// 3e-5 m, so |x_i − x_j(t − τ)|/c itself is only defined to ~1e-13 s and successive iterates can
// differ by that much forever. Stopping at a step ≤ 1e-12 s leaves a contraction error ≤ 1e-16 s,
// far below that rounding: 2–3 iterations from the instantaneous distance, 1 from a warm start.
constexpr double tolerance = 1e-12;
constexpr int max_iterations = 20;
}  // namespace

GeometricLtt::Solution GeometricLtt::solve(Mosa link, double t, const State& rx, double tau_guess) const {
  const int j = remote_sc_of(link);
  double tau = tau_guess > 0.0 ? tau_guess : (rx.x - light_time_state(j, t).x).norm() / c;
  State tx;
  Vec3 D;
  double d = 0.0, shapiro_term = 0.0;
  for (int it = 0;; ++it) {
    tx = light_time_state(j, t - tau);
    D = rx.x - tx.x;
    d = D.norm();
    double next = d / c;
    if (shapiro_) {
      const double re = tx.x.norm(), rr = rx.x.norm();
      shapiro_term = constants::sun_schwarzschild / c * std::log((re + rr + d) / (re + rr - d));
      next += shapiro_term;
    }
    const double step = next - tau;
    tau = next;
    if (std::abs(step) <= tolerance) break;
    if (it == max_iterations)
      throw NumericalError(description() + ": light travel time iteration did not converge for link " +
                           std::string(name(link)) + " at t = " + std::to_string(t) + " s");
  }
  // Differentiate c·τ = d (+ Shapiro): every term is linear in τ̇, so τ̇ = A / (1 − B).
  const Vec3 n = D / d;
  const double d0 = n.dot(rx.v - tx.v), d1 = n.dot(tx.v);  // ḋ = d0 + d1·τ̇
  double A = d0 / c, B = d1 / c;
  if (shapiro_) {
    const double re = tx.x.norm(), rr = rx.x.norm();
    const double e0 = tx.x.dot(tx.v) / re;  // ṙ_e = e0·(1 − τ̇)
    const double q0 = rx.x.dot(rx.v) / rr;  // ṙ_r
    const double P = re + rr + d, M = re + rr - d, k = constants::sun_schwarzschild / c;
    A += k * ((e0 + q0 + d0) / P - (e0 + q0 - d0) / M);
    B += k * ((-e0 + d1) / P - (-e0 - d1) / M);
  }
  return {tau, A / (1.0 - B)};
}

double GeometricLtt::ltt(Mosa link, double t) const {
  check_time(t, "light travel time");
  return solve(link, t, state(sc_of(link), t), 0.0).tau;
}

double GeometricLtt::ltt_rate(Mosa link, double t) const {
  check_time(t, "light travel time rate");
  return solve(link, t, state(sc_of(link), t), 0.0).rate;
}

LinkSeries GeometricLtt::link_series(const TimeGrid& grid) const {
  require_range(grid.t0, grid.t_end());
  LinkSeries out;
  for (Mosa m : all_mosas) {
    out.ltt[m].resize(grid.size);
    out.ltt_rate[m].resize(grid.size);
  }
  PerMosa<double> guess;
  for (Mosa m : all_mosas) guess[m] = 0.0;
  for (std::size_t k = 0; k < grid.size; ++k) {
    const double t = grid.time(k);
    PerSc<State> rx;  // t lies in the range checked above
    for (int i = 1; i <= 3; ++i) rx.sc(i) = light_time_state(i, t);
    for (Mosa m : all_mosas) {
      // Warm start from the previous sample: τ moves by τ̇·dt ≲ 1e-8·dt, so 1–2 iterations remain.
      const Solution s = solve(m, t, rx.sc(sc_of(m)), guess[m]);
      out.ltt[m][k] = s.tau;
      out.ltt_rate[m][k] = s.rate;
      guess[m] = s.tau + s.rate * grid.dt;
    }
  }
  return out;
}

}  // namespace ttlsim::orbits
