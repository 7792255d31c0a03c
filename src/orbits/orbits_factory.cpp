#include "orbits/orbits_factory.hpp"

#include <set>

#include "core/error.hpp"
#include "orbits/lisa_orbits_file.hpp"
#include "orbits/static_orbits.hpp"

namespace ttlsim::orbits {
namespace {

class Reader {
 public:
  Reader(const toml::table& t, std::string where) : t_(t), where_(std::move(where)) {}

  void allow(std::initializer_list<const char*> keys) {
    std::set<std::string> ok(keys.begin(), keys.end());
    for (auto&& [k, v] : t_)
      if (!ok.count(std::string(k.str()))) {
        std::string list;
        for (const auto& o : ok) list += (list.empty() ? "" : ", ") + o;
        throw InputError(where_ + ": unknown key '" + std::string(k.str()) +
                         "' for this kind (allowed: " + list + ")");
      }
  }
  std::string string(const char* key, bool required, const std::string& fallback = {}) const {
    const toml::node* n = t_.get(key);
    if (!n) {
      if (required) throw InputError(where_ + ": missing key '" + key + "'");
      return fallback;
    }
    if (!n->is_string()) throw InputError(where_ + ": key '" + key + "' must be a string");
    return *n->value<std::string>();
  }
  double number(const char* key, double fallback, double lo, double hi) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    if (!n->is_number()) throw InputError(where_ + ": key '" + key + "' must be a number");
    const double v = *n->value<double>();
    if (!(v >= lo && v <= hi))
      throw InputError(where_ + ": " + key + " = " + std::to_string(v) + " outside the allowed range [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  bool boolean(const char* key, bool fallback) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    if (!n->is_boolean()) throw InputError(where_ + ": key '" + key + "' must be true or false");
    return *n->value<bool>();
  }
  const toml::table& table() const { return t_; }
  const std::string& where() const { return where_; }

 private:
  const toml::table& t_;
  std::string where_;
};

std::string resolve(const std::filesystem::path& base, const std::string& p) {
  const std::filesystem::path path(p);
  return (path.is_absolute() ? path : base / path).string();
}

}  // namespace

OrbitsConfig orbits_config_from_toml(const toml::table& table, const std::filesystem::path& base_dir,
                                     const std::string& where) {
  Reader r(table, where);
  OrbitsConfig c;
  c.kind = r.string("kind", true);
  const double big = 1e15;
  if (c.kind == "keplerian") {
    r.allow({"kind", "arm_length", "semi_major_axis", "lambda1", "m1", "t_init", "shapiro"});
    c.keplerian.arm_length = r.number("arm_length", c.keplerian.arm_length, 1e6, 1e11);
    c.keplerian.semi_major_axis = r.number("semi_major_axis", c.keplerian.semi_major_axis, 1e10, 1e13);
    c.keplerian.lambda1 = r.number("lambda1", 0.0, -big, big);
    c.keplerian.m1 = r.number("m1", 0.0, -big, big);
    c.keplerian.t_init = r.number("t_init", 0.0, -big, big);
    c.shapiro = c.keplerian.shapiro = r.boolean("shapiro", false);
  } else if (c.kind == "static") {
    r.allow({"kind", "arm_length"});
    c.keplerian.arm_length = r.number("arm_length", c.keplerian.arm_length, 1e6, 1e11);
  } else if (c.kind == "lisa-orbits-file") {
    r.allow({"kind", "path", "epoch"});
    c.path = resolve(base_dir, r.string("path", true));
    if (table.get("epoch")) c.epoch = r.number("epoch", 0.0, -big, big);
  } else if (c.kind == "oem") {
    r.allow({"kind", "paths", "epoch", "frame", "shapiro"});
    const toml::array* paths = table.get_as<toml::array>("paths");
    if (!paths || paths->size() != 3)
      throw InputError(where + ": key 'paths' must be an array of 3 OEM file paths (spacecraft 1, 2, 3)");
    for (std::size_t k = 0; k < 3; ++k) {
      const auto s = (*paths)[k].value<std::string>();
      if (!s) throw InputError(where + ": paths[" + std::to_string(k) + "] must be a string");
      c.oem_paths[k] = resolve(base_dir, *s);
    }
    c.oem_epoch = r.string("epoch", false, paper_t0_tcb);
    seconds_between(c.oem_epoch, c.oem_epoch);  // validates the format
    const std::string frame = r.string("frame", false, "ecliptic");
    if (frame == "ecliptic")
      c.oem_frame = OemFrame::ecliptic;
    else if (frame == "file")
      c.oem_frame = OemFrame::file;
    else
      throw InputError(where + ": frame = '" + frame + "'; allowed: \"ecliptic\", \"file\"");
    c.shapiro = r.boolean("shapiro", false);
  } else {
    throw InputError(where + ": kind = '" + c.kind +
                     "'; allowed: \"keplerian\", \"static\", \"lisa-orbits-file\", \"oem\"");
  }
  return c;
}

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
