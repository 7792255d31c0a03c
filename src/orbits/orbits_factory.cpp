#include "orbits/orbits_factory.hpp"

#include "core/error.hpp"
#include "orbits/lisa_orbits_file.hpp"
#include "orbits/static_orbits.hpp"

namespace ttlsim::orbits {

std::unique_ptr<Orbits> make_orbits(const OrbitsConfig& c) {
  if (c.kind == "keplerian") {
    KeplerianParameters p = c.keplerian;
    p.shapiro = c.shapiro;
    return std::make_unique<KeplerianOrbits>(p);
  }
  if (c.kind == "static") return std::make_unique<StaticOrbits>(c.keplerian.arm_length);
  if (c.kind == "lisa-orbits-file" && !c.file_image.empty())
    return std::make_unique<LisaOrbitsFile>(io::File::open_image(c.file_image, c.path), c.epoch);
  if (c.kind == "lisa-orbits-file") return std::make_unique<LisaOrbitsFile>(c.path, c.epoch);
  if (c.kind == "oem") {
    OemOptions o;
    o.shapiro = c.shapiro;
    o.frame = c.oem_frame;
    if (!c.oem_texts[0].empty())
      return std::make_unique<OemOrbits>(OemOrbits::from_texts(c.oem_texts, c.oem_paths, o, c.oem_epoch));
    return std::make_unique<OemOrbits>(OemOrbits::from_files(c.oem_paths, o, c.oem_epoch));
  }
  throw InputError("orbits: unknown kind '" + c.kind +
                   "'; allowed: keplerian, static, lisa-orbits-file, oem");
}

std::unique_ptr<Orbits> make_orbits(const OrbitsConfig& c, double t0, double t1) {
  auto o = make_orbits(c);
  o->require_range(t0, t1);
  return o;
}

}  // namespace ttlsim::orbits
