#include "control/loop_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace ttlsim::control {

namespace {

using cd = std::complex<double>;
constexpr double two_pi = 6.283185307179586476925;

LoopModel build(const DfacsConfig& cfg, DiscretePlant plant, const std::vector<LoopId>& ids,
                Eigen::VectorXd sensor_noise) {
  LoopModel m;
  m.plant = std::move(plant);
  m.loops = ids;
  m.fs = cfg.fs;
  m.sensor_noise_asd = std::move(sensor_noise);
  Eigen::Index axes = 0, act = 0, noise = 0, out = 0;
  for (LoopId id : ids) {
    const LoopConfig& l = cfg.loop(id);
    m.axis_offset.push_back(axes);
    axes += l.n_axes();
    act += l.output_matrix.cols();
    noise += l.noise_matrix.cols();
    out += l.output_matrix.rows();
  }
  if (out != m.plant.system.n_inputs())
    throw std::invalid_argument("loop outputs do not match the plant inputs");
  m.input_matrix = Eigen::MatrixXd::Zero(axes, m.plant.n_raw);
  m.output_matrix = Eigen::MatrixXd::Zero(out, act);
  m.noise_matrix = Eigen::MatrixXd::Zero(out, noise);
  m.actuation_noise_asd.resize(noise);
  Eigen::Index a = 0, c = 0, n = 0, o = 0;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const LoopConfig& l = cfg.loop(ids[k]);
    m.input_matrix.middleRows(a, l.n_axes()) = l.input_matrix;
    m.output_matrix.block(o, c, l.output_matrix.rows(), l.output_matrix.cols()) = l.output_matrix;
    m.noise_matrix.block(o, n, l.noise_matrix.rows(), l.noise_matrix.cols()) = l.noise_matrix;
    for (Eigen::Index j = 0; j < l.noise_matrix.cols(); ++j)
      m.actuation_noise_asd(n + j) = l.noise_asd[static_cast<std::size_t>(j)];
    m.controller = k == 0 ? l.controller : append(m.controller, l.controller);
    m.actuation = k == 0 ? l.actuation : append(m.actuation, l.actuation);
    a += l.n_axes();
    c += l.output_matrix.cols();
    n += l.noise_matrix.cols();
    o += l.output_matrix.rows();
  }
  return m;
}

cd z_of(double f, double fs) { return std::polar(1.0, two_pi * f / fs); }

// M_out·Act·K·M_in: plant input per raw sensor value (the controller, sign not included).
Eigen::MatrixXcd controller_tf(const LoopModel& m, cd z) {
  return m.output_matrix.cast<cd>() * m.actuation.response(z) * m.controller.response(z) *
         m.input_matrix.cast<cd>();
}

double log_bisect(double f0, double f1, const auto& g) {  // g changes sign on [f0, f1]
  const double s0 = g(f0) > 0;
  for (int it = 0; it < 60; ++it) {
    const double fm = std::sqrt(f0 * f1);
    ((g(fm) > 0) == s0 ? f0 : f1) = fm;
  }
  return std::sqrt(f0 * f1);
}

}  // namespace

LoopModel angular_model(const DfacsConfig& cfg, const AnalysisParameters& p) {
  Eigen::VectorXd w(4);
  w << p.dws_eta, p.dws_phi, p.dws_eta, p.dws_phi;
  return build(cfg, angular_plant(p, cfg.fs), {LoopId::attitude, LoopId::mosa}, w);
}

LoopModel translational_model(const DfacsConfig& cfg, const AnalysisParameters& p) {
  Eigen::VectorXd w(6);
  w << p.ifo_x, p.grs_y, p.grs_z, p.ifo_x, p.grs_y, p.grs_z;
  return build(cfg, translational_plant(p, cfg.fs), {LoopId::drag_free, LoopId::suspension}, w);
}

Eigen::MatrixXcd return_ratio(const LoopModel& m, double f) {
  const cd z = z_of(f, m.fs);
  const Eigen::MatrixXcd G = m.plant.system.response(z).topRows(m.plant.n_raw);
  return m.input_matrix.cast<cd>() * G * m.output_matrix.cast<cd>() * m.actuation.response(z) *
         m.controller.response(z);
}

std::complex<double> loop_at_a_time(const LoopModel& m, double f, Eigen::Index i) {
  const Eigen::MatrixXcd L = return_ratio(m, f);
  const Eigen::Index n = L.rows();
  if (n == 1) return L(0, 0);
  std::vector<Eigen::Index> rest;
  for (Eigen::Index k = 0; k < n; ++k)
    if (k != i) rest.push_back(k);
  const Eigen::Index r = static_cast<Eigen::Index>(rest.size());
  Eigen::MatrixXcd Lrr(r, r), Lri(r, 1), Lir(1, r);
  for (Eigen::Index a = 0; a < r; ++a) {
    Lri(a, 0) = L(rest[a], i);
    Lir(0, a) = L(i, rest[a]);
    for (Eigen::Index b = 0; b < r; ++b) Lrr(a, b) = L(rest[a], rest[b]);
  }
  const Eigen::MatrixXcd S = (Eigen::MatrixXcd::Identity(r, r) + Lrr).partialPivLu().solve(Lri);
  return L(i, i) - (Lir * S)(0, 0);
}

std::vector<AxisMargins> stability_margins(const LoopModel& m) {
  std::vector<AxisMargins> out;
  const int n_grid = 3000;
  const double f_lo = 1e-6, f_hi = 0.5 * m.fs * (1.0 - 1e-9);
  std::vector<double> fg(n_grid);
  for (int k = 0; k < n_grid; ++k) fg[k] = f_lo * std::pow(f_hi / f_lo, double(k) / (n_grid - 1));
  for (std::size_t li = 0; li < m.loops.size(); ++li) {
    const Eigen::Index n_ax =
        (li + 1 < m.loops.size() ? m.axis_offset[li + 1] : m.n_axes()) - m.axis_offset[li];
    for (Eigen::Index ax = 0; ax < n_ax; ++ax) {
      const Eigen::Index i = m.axis_offset[li] + ax;
      auto l = [&](double f) { return loop_at_a_time(m, f, i); };
      auto mag = [&](double f) { return std::abs(l(f)) - 1.0; };
      auto im = [&](double f) { return l(f).imag(); };
      AxisMargins am;
      am.loop = m.loops[li];
      am.axis = ax;
      am.phase_margin_deg = 180.0;
      am.gain_margin_db = std::numeric_limits<double>::infinity();
      std::vector<cd> lv(n_grid);
      for (int k = 0; k < n_grid; ++k) lv[k] = l(fg[k]);
      for (int k = 0; k + 1 < n_grid; ++k) {
        if ((std::abs(lv[k]) > 1.0) != (std::abs(lv[k + 1]) > 1.0)) {
          const double fc = log_bisect(fg[k], fg[k + 1], mag);
          am.gain_crossover_hz.push_back(fc);
          am.phase_margin_deg =
              std::min(am.phase_margin_deg, 180.0 - std::abs(std::arg(l(fc))) * 180.0 / constants::pi);
        }
        if ((lv[k].imag() > 0) != (lv[k + 1].imag() > 0) && lv[k].real() < 0 && lv[k + 1].real() < 0) {
          const double fp = log_bisect(fg[k], fg[k + 1], im);
          am.phase_crossover_hz.push_back(fp);
          am.gain_margin_db = std::min(am.gain_margin_db, std::abs(20.0 * std::log10(std::abs(l(fp)))));
        }
      }
      // At the Nyquist frequency L is real: a negative real value there is a phase crossover too.
      const bool found = !am.phase_crossover_hz.empty() && am.phase_crossover_hz.back() > 0.999 * f_hi;
      if (!found && lv.back().real() < 0 && std::abs(lv.back().imag()) < 1e-6 * std::abs(lv.back())) {
        am.phase_crossover_hz.push_back(fg.back());
        am.gain_margin_db = std::min(am.gain_margin_db, std::abs(20.0 * std::log10(std::abs(lv.back()))));
      }
      out.push_back(am);
    }
  }
  return out;
}

Eigen::MatrixXd closed_loop_matrix(const LoopModel& m) {
  const StateSpace& P = m.plant.system;
  const StateSpace& K = m.controller;
  const StateSpace& Ac = m.actuation;
  const Eigen::Index np = P.n_states(), nk = K.n_states(), na = Ac.n_states();
  const Eigen::MatrixXd Ep = -m.input_matrix * P.C().topRows(m.plant.n_raw);  // e = Ep x_p
  const Eigen::MatrixXd BM = P.B() * m.output_matrix;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(np + nk + na, np + nk + na);
  A.block(0, 0, np, np) = P.A() + BM * Ac.D() * K.D() * Ep;
  A.block(0, np, np, nk) = BM * Ac.D() * K.C();
  A.block(0, np + nk, np, na) = BM * Ac.C();
  A.block(np, 0, nk, np) = K.B() * Ep;
  A.block(np, np, nk, nk) = K.A();
  A.block(np + nk, 0, na, np) = Ac.B() * K.D() * Ep;
  A.block(np + nk, np, na, nk) = Ac.B() * K.C();
  A.block(np + nk, np + nk, na, na) = Ac.A();
  return A;
}

ClosedLoopPoles closed_loop_poles(const LoopModel& m) {
  const Eigen::MatrixXd A = closed_loop_matrix(m);
  const Eigen::Index n = A.rows();
  std::vector<bool> unreach(static_cast<std::size_t>(n), false);
  for (Eigen::Index s : m.plant.unreachable) unreach[static_cast<std::size_t>(s)] = true;
  const Eigen::MatrixXd BN = m.plant.system.B() * m.noise_matrix;
  std::vector<Eigen::Index> keep, drop;
  for (Eigen::Index s = 0; s < n; ++s) (unreach[static_cast<std::size_t>(s)] ? drop : keep).push_back(s);
  // The dropped states must be driven by nothing but themselves (block-triangular closed loop).
  const double scale = A.cwiseAbs().maxCoeff();
  for (Eigen::Index s : drop) {
    for (Eigen::Index k : keep)
      if (std::abs(A(s, k)) > 1e-12 * scale)
        throw NumericalError("closed_loop_poles: state declared unreachable is driven by the loop");
    if (BN.row(s).cwiseAbs().maxCoeff() > 1e-12 * BN.cwiseAbs().maxCoeff())
      throw NumericalError("closed_loop_poles: state declared unreachable is driven by actuation noise");
  }
  auto sub = [&](const std::vector<Eigen::Index>& idx) {
    Eigen::MatrixXd S(idx.size(), idx.size());
    for (std::size_t a = 0; a < idx.size(); ++a)
      for (std::size_t b = 0; b < idx.size(); ++b) S(a, b) = A(idx[a], idx[b]);
    return S;
  };
  ClosedLoopPoles p;
  p.reachable = Eigen::EigenSolver<Eigen::MatrixXd>(sub(keep), false).eigenvalues();
  if (!drop.empty()) p.unreachable = Eigen::EigenSolver<Eigen::MatrixXd>(sub(drop), false).eigenvalues();
  return p;
}

Eigen::VectorXd NoisePrediction::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::out_of_range("NoisePrediction: no channel '" + name + "'");
  return asd.col(it - names.begin());
}

NoisePrediction predict_noise(const LoopModel& m, const std::vector<double>& f) {
  NoisePrediction out;
  out.f = f;
  const Eigen::Index nr = m.plant.n_raw;
  const Eigen::Index nt = m.plant.system.n_outputs() - nr;
  out.names = m.plant.truth_names;
  for (const auto& s : m.plant.raw_names) out.names.push_back(s);
  for (std::size_t li = 0; li < m.loops.size(); ++li) {
    const Eigen::Index n_ax =
        (li + 1 < m.loops.size() ? m.axis_offset[li + 1] : m.n_axes()) - m.axis_offset[li];
    for (Eigen::Index ax = 0; ax < n_ax; ++ax)
      out.names.push_back(std::string(loop_name(m.loops[li])) + "_" + std::to_string(ax));
  }
  const Eigen::Index nch = static_cast<Eigen::Index>(out.names.size());
  out.asd.resize(static_cast<Eigen::Index>(f.size()), nch);
  const Eigen::Index nin = m.plant.system.n_inputs();
  for (std::size_t k = 0; k < f.size(); ++k) {
    const cd z = z_of(f[k], m.fs);
    const Eigen::MatrixXcd G = m.plant.system.response(z);
    const Eigen::MatrixXcd Gr = G.topRows(nr), Gt = G.bottomRows(nt);
    const Eigen::MatrixXcd Kt = controller_tf(m, z);
    // plant input u = (I + Kt Gr)⁻¹ (N n − Kt w)
    const auto lu = (Eigen::MatrixXcd::Identity(nin, nin) + Kt * Gr).partialPivLu();
    const Eigen::MatrixXcd Hn = lu.solve(m.noise_matrix.cast<cd>());
    const Eigen::MatrixXcd Hw = -lu.solve(Kt);
    Eigen::MatrixXcd Tn(nch, Hn.cols()), Tw(nch, nr);
    Tn << Gt * Hn, Gr * Hn, m.input_matrix.cast<cd>() * Gr * Hn;
    const Eigen::MatrixXcd raw_w = Gr * Hw + Eigen::MatrixXcd::Identity(nr, nr);
    Tw << Gt * Hw, raw_w, m.input_matrix.cast<cd>() * raw_w;
    const Eigen::VectorXd psd =
        Tn.cwiseAbs2() * m.actuation_noise_asd.cwiseAbs2() + Tw.cwiseAbs2() * m.sensor_noise_asd.cwiseAbs2();
    out.asd.row(static_cast<Eigen::Index>(k)) = psd.cwiseSqrt().transpose();
  }
  return out;
}

}  // namespace ttlsim::control
