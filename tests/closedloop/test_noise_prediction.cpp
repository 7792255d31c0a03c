// A noisy closed-loop run of one spacecraft (App. A noise levels, DWS 0.2 nrad/√Hz) against the
// linear prediction of control/ built from the same matrices (agreement within 20%).
// 3e4 s at 16 Hz; Welch (Nuttall4, 4000 s segments); compared in log-spaced bands of 2–200 mHz so
// the Welch scatter (~10% per bin) averages down.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "closedloop/constellation.hpp"
#include "closedloop/spacecraft_loop.hpp"
#include "control/loop_analysis.hpp"
#include "core/noise_stream.hpp"
#include "core/parameters.hpp"
#include "dsp/fir_design.hpp"
#include "dsp/welch.hpp"
#include "orbits/keplerian_orbits.hpp"
#include "sensing/dws.hpp"
#include "support/shared_data.hpp"

using namespace ttlsim;

TEST(ClosedLoopNoise, SimulatedAsdsMatchLinearPrediction) {
  const auto file = ttlsim::testing::source_dir() / "params/lisa.toml";
  const Parameters p = load_parameters(file);
  const control::DfacsConfig cfg = control::load_dfacs(file);
  closedloop::SpacecraftLoop loop(p.plant, cfg);
  loop.reset(dynamics::PlantState::Zero());
  const double fs = cfg.fs;
  const auto sig = [&](double asd) { return sensing::white_sigma(asd, fs); };
  const NoiseKey key{20261213, 1};
  std::map<std::string, NoiseStream> s;
  for (const char* n : {"dws_eta1", "dws_phi1", "dws_eta2", "dws_phi2", "t_theta", "t_eta", "t_phi",
                        "t_mosa",   "f_x",      "f_y",      "f_z",      "ifo1",    "ifo2",  "grs_y1",
                        "grs_z1",   "grs_y2",   "grs_z2",   "fy1",      "fz1",     "fy2",   "fz2"})
    s.emplace(n, NoiseStream(key, n));
  const auto g = [&](const char* n) { return s.at(n).gaussian(); };
  const auto& sn = p.sensing;
  const auto& an = p.actuation;

  const std::size_t n = static_cast<std::size_t>(3e4 * fs);
  std::map<std::string, std::vector<double>> ts;
  for (const char* c : {"theta", "eta", "phi", "mosa1_phi", "dws_eta1", "dws_phi1"}) ts[c].reserve(n);
  const dynamics::OrbitInput still;  // static frame, φ_b = π/3: the linear model's operating point
  for (std::size_t k = 0; k < n; ++k) {
    closedloop::StepNoise w;
    w.dws.mosa[0] = {g("dws_eta1") * sig(sn.dws_eta), g("dws_phi1") * sig(sn.dws_phi)};
    w.dws.mosa[1] = {g("dws_eta2") * sig(sn.dws_eta), g("dws_phi2") * sig(sn.dws_phi)};
    w.torque << g("t_theta") * sig(an.torque_theta), g("t_eta") * sig(an.torque_eta),
        g("t_phi") * sig(an.torque_phi);
    w.mosa_torque = g("t_mosa") * sig(an.mosa_t_phi);
    w.thrust << g("f_x") * sig(an.thrust_x), g("f_y") * sig(an.thrust_y), g("f_z") * sig(an.thrust_z);
    w.grs_force << g("fy1") * sig(an.grs_fy), g("fz1") * sig(an.grs_fz), g("fy2") * sig(an.grs_fy),
        g("fz2") * sig(an.grs_fz);
    w.tm[0].ifo_x = g("ifo1") * sig(sn.ifo_x);
    w.tm[1].ifo_x = g("ifo2") * sig(sn.ifo_x);
    w.tm[0].grs(1) = g("grs_y1") * sig(sn.grs_y);
    w.tm[0].grs(2) = g("grs_z1") * sig(sn.grs_z);
    w.tm[1].grs(1) = g("grs_y2") * sig(sn.grs_y);
    w.tm[1].grs(2) = g("grs_z2") * sig(sn.grs_z);
    // Outputs at t_k: the state the sensors read this step and the DWS readout itself.
    const dynamics::PlantState x = loop.state();
    loop.step(still, w);
    ts["theta"].push_back(x(0));
    ts["eta"].push_back(x(1));
    ts["phi"].push_back(x(2));
    ts["mosa1_phi"].push_back(dynamics::mosa_alpha(x, 0)(2));
    ts["dws_eta1"].push_back(loop.readout().dws.mosa[0].eta);
    ts["dws_phi1"].push_back(loop.readout().dws.mosa[0].phi);
  }

  dsp::WelchOptions opt;
  opt.nperseg = static_cast<std::size_t>(4000 * fs);
  const control::LoopModel m = control::angular_model(cfg, control::load_analysis_parameters(file));
  const std::vector<double> edges = {2e-3, 4e-3, 8e-3, 15e-3, 25e-3, 40e-3, 60e-3, 100e-3, 200e-3};
  for (const auto& [name, x] : ts) {
    const dsp::Spectrum sp = dsp::welch(x, fs, opt);
    const control::NoisePrediction pr = control::predict_noise(m, sp.f);
    const Eigen::VectorXd want = pr.column(name);
    std::printf("%-9s", name.c_str());
    for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
      double ps = 0.0, pp = 0.0;
      int cnt = 0;
      for (std::size_t k = 0; k < sp.f.size(); ++k)
        if (sp.f[k] >= edges[b] && sp.f[k] < edges[b + 1]) {
          ps += sp.psd[k];
          pp += want(static_cast<Eigen::Index>(k)) * want(static_cast<Eigen::Index>(k));
          ++cnt;
        }
      ASSERT_GT(cnt, 0);
      const double ratio = std::sqrt(ps / pp);
      std::printf(" %5.1f-%5.1f mHz: %.3f (%.3g)", edges[b] * 1e3, edges[b + 1] * 1e3, ratio,
                  std::sqrt(pp / cnt));
      EXPECT_NEAR(ratio, 1.0, 0.2) << name << " band " << edges[b] << "-" << edges[b + 1] << " Hz";
    }
    std::printf("\n");
  }
}

// Reference run (optimisations must not change results beyond 1e-12 relative): a short
// three-spacecraft SimProducts run, every App. A noise and the ADC, on Keplerian orbits, against
// values stored from the implementation before the closed-loop speed work (commit "closedloop
// reference run"). Per channel: the sum of squares over the run and one sample in the middle.
namespace {
struct ReferenceValue {
  const char* name;
  double sum_sq;
  double sample;
};
// Written by TTLSIM_PRINT_REFERENCE=1 test_closedloop_noise_prediction --gtest_filter=ClosedLoopReference.*
const ReferenceValue reference_values[] = {
    {"states/sc1/theta", 6.9606372729801368e-17, -7.6860030956470569e-11},
    {"states/sc1/eta", 4.1343352876108311e-17, 2.9224814247699553e-10},
    {"states/sc1/phi", 9.1785923580130812e-17, -1.798517272202402e-10},
    {"states/sc1/theta_rate", 1.1932999930870555e-17, 3.4059244705246584e-11},
    {"states/sc1/eta_rate", 5.5163292689694759e-18, 2.0519663653150222e-11},
    {"states/sc1/phi_rate", 8.358951854280067e-18, -8.9961619287796559e-11},
    {"states/mosa12/theta", 1.1480685531205676e-41, 3.3405388320996131e-23},
    {"states/mosa12/eta", 1.5431432957338944e-41, 3.8743317783812589e-23},
    {"states/mosa12/phi", 4.1323042578980663e-20, -8.6778999178222373e-13},
    {"states/mosa12/theta_rate", 7.4483573337595035e-43, 1.2569491776706962e-23},
    {"states/mosa12/eta_rate", 1.0000084725458838e-42, 1.4499137587009656e-23},
    {"states/mosa12/phi_rate", 1.726895364314721e-23, 4.14601082088075e-14},
    {"dws_eta/12", 1.7141628242438316e-16, 7.8219927743091595e-11},
    {"dws_phi/12", 2.085737828391611e-16, -1.2418678009297214e-10},
    {"dws_eta_rate/12", 5.7433995949561791e-15, -2.737940854663574e-09},
    {"dws_phi_rate/12", 5.692113877402155e-15, 1.1646358665188121e-09},
    {"mosa_eta/12", 4.8151498633510431e-17, 2.9168005000429305e-10},
    {"mosa_phi/12", 9.1707534686740046e-17, -1.8071951718927262e-10},
    {"mosa_eta_rate/12", 7.1911037677738153e-18, 8.1901845323474107e-13},
    {"mosa_phi_rate/12", 8.3585456440086344e-18, -8.992015917944893e-11},
    {"bench_velocity/12", 2.3228127049776653e-17, 1.3191821005788779e-11},
    {"tm_velocity/12", 8.9477436009278634e-21, 2.0805338937181227e-12},
    {"states/mosa13/theta", 1.1461197332478763e-41, 3.3395730456405194e-23},
    {"states/mosa13/eta", 1.5440095293985529e-41, -3.87470173900308e-23},
    {"states/mosa13/phi", 4.1323042578980663e-20, 8.6778999178222373e-13},
    {"states/mosa13/theta_rate", 7.4221003907597312e-43, 1.246566142278842e-23},
    {"states/mosa13/eta_rate", 1.0011762497284359e-42, -1.4538913351670405e-23},
    {"states/mosa13/phi_rate", 1.726895364314721e-23, -4.14601082088075e-14},
    {"dws_eta/13", 1.6792772063156607e-16, 3.7730422458134924e-10},
    {"dws_phi/13", 2.1629783848145085e-16, -3.1338811047195446e-10},
    {"dws_eta_rate/13", 5.6315763652657425e-15, -6.0669942170556152e-10},
    {"dws_phi_rate/13", 5.6910378802892294e-15, -1.8799878149464724e-09},
    {"mosa_eta/13", 4.8570668532941196e-17, 2.1508166406691198e-10},
    {"mosa_phi/13", 9.1946958558602303e-17, -1.7898393724005195e-10},
    {"mosa_eta_rate/13", 7.0280838087906542e-18, 3.4762319492578241e-11},
    {"mosa_phi_rate/13", 8.3593926024752643e-18, -9.0003079403348169e-11},
    {"bench_velocity/13", 2.420205960406269e-17, 6.4229329345621251e-11},
    {"tm_velocity/13", 8.9292159778463879e-21, 2.0790046932636958e-12},
    {"states/sc2/theta", 9.0859132191927501e-17, 1.2344282287639603e-10},
    {"states/sc2/eta", 3.5312466771433349e-17, -1.5980762122612428e-10},
    {"states/sc2/phi", 5.8248917672112028e-17, -2.7765721985279109e-10},
    {"states/sc2/theta_rate", 1.3669777109786965e-17, 4.1048204165453261e-11},
    {"states/sc2/eta_rate", 4.3249793024395027e-18, 5.7691566490133014e-11},
    {"states/sc2/phi_rate", 6.6578998735260031e-18, -1.7835130812389745e-10},
    {"states/mosa23/theta", 1.1464859683324351e-40, 8.1779807553487193e-23},
    {"states/mosa23/eta", 1.6606166458013055e-47, -3.7111491313252812e-26},
    {"states/mosa23/phi", 9.9694194052373876e-20, -1.0467668732021049e-11},
    {"states/mosa23/theta_rate", 3.1917926186936767e-42, -6.64199673797028e-23},
    {"states/mosa23/eta_rate", 4.0850714148056904e-46, -1.9688780381961306e-27},
    {"states/mosa23/phi_rate", 4.2861817592294582e-23, -5.0203419243627555e-14},
    {"dws_eta/23", 1.8647214428164912e-16, 5.0750587585363805e-10},
    {"dws_phi/23", 1.6660418804382754e-16, -1.3233540359288997e-10},
    {"dws_eta_rate/23", 5.5296410935946485e-15, 1.4955564687242509e-09},
    {"dws_phi_rate/23", 5.5809358625496326e-15, 8.5679380208203125e-10},
    {"mosa_eta/23", 5.9142793768745493e-17, -2.0014528257291814e-10},
    {"mosa_phi/23", 5.8248751570662196e-17, -2.881248885776391e-10},
    {"mosa_eta_rate/23", 7.4880578381672884e-18, 2.9375026939134013e-11},
    {"mosa_phi_rate/23", 6.6578716088414701e-18, -1.7840151154237943e-10},
    {"bench_velocity/23", 2.465848588675971e-17, 1.0064351801471306e-10},
    {"tm_velocity/23", 4.6453200618529261e-20, 4.7487430883768122e-12},
    {"states/mosa21/theta", 2.8493052289436773e-41, -4.0799020215177642e-23},
    {"states/mosa21/eta", 3.8295412855413697e-41, -4.7253599401233124e-23},
    {"states/mosa21/phi", 9.9694194052373876e-20, 1.0467668732021049e-11},
    {"states/mosa21/theta_rate", 7.9342198179555011e-43, 3.3094523907292322e-23},
    {"states/mosa21/eta_rate", 1.0667197617965916e-42, 3.8395084243169551e-23},
    {"states/mosa21/phi_rate", 4.2861817592294582e-23, 5.0203419243627555e-14},
    {"dws_eta/21", 1.5966357028319546e-16, 1.9595390658428231e-10},
    {"dws_phi/21", 1.8621919144939356e-16, -5.9746138724009613e-12},
    {"dws_eta_rate/21", 5.5253623036970549e-15, 8.6185258662791307e-10},
    {"dws_phi_rate/21", 6.0531339516422837e-15, -4.4711146946867165e-10},
    {"mosa_eta/21", 3.934997995171821e-17, -7.6492613317931265e-11},
    {"mosa_phi/21", 5.8448472162126052e-17, -2.67189551118052e-10},
    {"mosa_eta_rate/21", 5.8501988968285588e-18, 7.0493010944022071e-11},
    {"mosa_phi_rate/21", 6.6580138617877765e-18, -1.7830110469146758e-10},
    {"bench_velocity/21", 2.4153359918291844e-17, 7.1341703002141664e-11},
    {"tm_velocity/21", 8.8803583200019029e-21, 2.0758550618116314e-12},
    {"states/sc3/theta", 1.0587209135322596e-16, 2.4632915774998736e-10},
    {"states/sc3/eta", 5.1342656142125085e-17, 5.4823257966871253e-11},
    {"states/sc3/phi", 7.1708222283074922e-17, 5.9162493734195709e-12},
    {"states/sc3/theta_rate", 1.1821441791199017e-17, -1.5011807184730178e-10},
    {"states/sc3/eta_rate", 5.0954891057884402e-18, 4.4157680134762822e-11},
    {"states/sc3/phi_rate", 7.5443976918426061e-18, 1.4830739858574449e-10},
    {"states/mosa31/theta", 7.6742117397642024e-41, -2.801014816413728e-22},
    {"states/mosa31/eta", 1.0338280628090852e-40, 3.2573075481975447e-22},
    {"states/mosa31/phi", 1.8150013973380046e-19, 2.1002201866600427e-12},
    {"states/mosa31/theta_rate", 7.6394503599540611e-43, -1.2846829433492252e-23},
    {"states/mosa31/eta_rate", 1.0333497622197123e-42, 1.4853481158311838e-23},
    {"states/mosa31/phi_rate", 1.1567463105621965e-22, -3.4282368242459733e-13},
    {"dws_eta/31", 1.7417283689326742e-16, 6.4238208806889073e-11},
    {"dws_phi/31", 1.9528241930316477e-16, 4.9965510192094696e-10},
    {"dws_eta_rate/31", 5.6493795410603588e-15, -2.2440960921171103e-09},
    {"dws_phi_rate/31", 5.7732589129306889e-15, -6.2196852325334281e-10},
    {"mosa_eta/31", 6.1646173970954368e-17, -7.5922745055821517e-11},
    {"mosa_phi/31", 7.1381822722323627e-17, 8.0164695441859004e-12},
    {"mosa_eta_rate/31", 6.7075043738842787e-18, 1.1340669731793537e-10},
    {"mosa_phi_rate/31", 7.5440637063219413e-18, 1.4796457493059651e-10},
    {"bench_velocity/31", 2.9634193146645385e-17, 2.2879329704994365e-11},
    {"tm_velocity/31", 8.8634803369062638e-21, 2.0738609747477866e-12},
    {"states/mosa32/theta", 3.0932877979743266e-40, 5.6316792917770283e-22},
    {"states/mosa32/eta", 4.4855675567094295e-47, -4.0254996459867613e-25},
    {"states/mosa32/phi", 1.8150013973380046e-19, -2.1002201866600427e-12},
    {"states/mosa32/theta_rate", 3.0859977164629536e-42, 2.5701979072072756e-23},
    {"states/mosa32/eta_rate", 9.9420055555497243e-46, 3.0367898399917847e-26},
    {"states/mosa32/phi_rate", 1.1567463105621965e-22, 3.4282368242459733e-13},
    {"dws_eta/32", 1.7249551743618629e-16, 1.8430676467890614e-10},
    {"dws_phi/32", 1.9059595206953268e-16, -8.2041658951621466e-11},
    {"dws_eta_rate/32", 6.0208286441019812e-15, 2.5577294359435807e-09},
    {"dws_phi_rate/32", 5.6289176215595697e-15, -9.3171489867394241e-10},
    {"mosa_eta/32", 6.8396706279862306e-17, 1.7082550113944205e-10},
    {"mosa_phi/32", 7.2397622121091199e-17, 3.8160291958835662e-12},
    {"mosa_eta_rate/32", 6.8579029127235391e-18, -3.6966775668126675e-11},
    {"mosa_phi_rate/32", 7.5449630264042506e-18, 1.4865022226124505e-10},
    {"bench_velocity/32", 3.2047177738174426e-17, 4.7061859263851982e-11},
    {"tm_velocity/32", 4.6382705248318312e-20, 4.7444913765104077e-12},
};
}  // namespace

TEST(ClosedLoopReference, ShortNoisyRunMatchesTheStoredReference) {
  const auto file = ttlsim::testing::source_dir() / "params/lisa.toml";
  closedloop::ConstellationConfig c;
  c.params = load_parameters(file);
  c.dfacs = control::load_dfacs(file);
  c.key = NoiseKey{20261213, 11};
  c.adc_taps = dsp::kaiser_lowpass(240.0, 1.1, 2.9, 16.0);  // instrument::default_adc_taps(16 Hz)
  const orbits::KeplerianOrbits o;
  const closedloop::SimProducts p =
      closedloop::simulate_constellation(o, TimeGrid::from_rate(1000.0, 16.0, 400 * 16), c);
  const std::size_t mid = p.grid.size / 2;
  if (std::getenv("TTLSIM_PRINT_REFERENCE") != nullptr) {  // how reference_values was written
    for (const closedloop::Series& s : p.series) {
      double sq = 0.0;
      for (double v : s.data) sq += v * v;
      std::printf("    {\"%s\", %.17g, %.17g},\n", s.name.c_str(), sq, s.data[mid]);
    }
  }
  // The sample is compared relative to the channel's rms, not to itself: a sample may sit near a
  // zero crossing, and some channels (MOSA θ, η and their rates, held by the mount at ~1e-27) are
  // rounding-level residues whose individual samples carry no relative precision.
  std::size_t checked = 0;
  double worst_sq = 0.0, worst_sample = 0.0;
  for (const ReferenceValue& r : reference_values) {
    const std::vector<double>& x = p[r.name];
    double sq = 0.0;
    for (double v : x) sq += v * v;
    const double rms = std::sqrt(r.sum_sq / static_cast<double>(x.size()));
    worst_sq = std::max(worst_sq, std::abs(sq - r.sum_sq) / r.sum_sq);
    worst_sample = std::max(worst_sample, std::abs(x[mid] - r.sample) / rms);
    EXPECT_LE(std::abs(sq - r.sum_sq), 1e-12 * r.sum_sq) << r.name;
    EXPECT_LE(std::abs(x[mid] - r.sample), 1e-12 * rms) << r.name;
    ++checked;
  }
  std::printf(
      "reference run: %zu channels, %zu samples each, largest relative difference: sum of squares %.3g, "
      "mid sample %.3g (of the rms)\n",
      checked, p.grid.size, worst_sq, worst_sample);
  EXPECT_EQ(checked, p.series.size());
}
