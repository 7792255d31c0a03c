#include "instrument/instrument_noises.hpp"

#include <algorithm>
#include <string>

namespace ttlsim::instrument {

namespace {
template <class Channel>
void make(Channel& ch, bool on, NoiseKey key, const char* name, const PsdShape& shape, double fs) {
  if (!on) return;
  for (Mosa m : all_mosas) {
    const std::string stream = std::string("instrument/") + name + "/" + std::string(ttlsim::name(m));
    ch.gen[m].emplace(NoiseStream(key, stream), shape, fs);
  }
}
}  // namespace

InstrumentNoises::InstrumentNoises(NoiseKey key, const InstrumentNoise& lv, const NoiseSwitches& on,
                                   double fs) {
  make(laser_, on.laser, key, "laser", PsdShape::laser(lv.laser), fs);
  make(oms_isi_, on.oms_isi, key, "oms_isi", PsdShape::oms_frequency(lv.oms_isi), fs);
  make(oms_rfi_, on.oms_rfi, key, "oms_rfi", PsdShape::oms_frequency(lv.oms_rfi), fs);
  make(oms_tmi_, on.oms_tmi, key, "oms_tmi", PsdShape::oms_frequency(lv.oms_tmi), fs);
  make(backlink_, on.backlink, key, "backlink", PsdShape::backlink_frequency(lv.backlink), fs);
  make(tm_, on.test_mass, key, "test_mass", PsdShape::test_mass_velocity(lv.testmass), fs);
}

void InstrumentNoises::Channel::generate(const PerMosa<std::span<double>>& out) {
  for (Mosa m : all_mosas) {
    if (gen[m])
      gen[m]->generate(out[m]);
    else
      std::fill(out[m].begin(), out[m].end(), 0.0);
  }
}

void InstrumentNoises::generate(const NoiseBlock& b) {
  laser_.generate(b.laser);
  oms_isi_.generate(b.oms_isi);
  oms_rfi_.generate(b.oms_rfi);
  oms_tmi_.generate(b.oms_tmi);
  backlink_.generate(b.backlink);
  tm_.generate(b.tm_velocity);
}

}  // namespace ttlsim::instrument
