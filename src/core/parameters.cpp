#include "core/parameters.hpp"

#include <toml++/toml.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/data_roots.hpp"
#include "core/error.hpp"
#include "core/read_file.hpp"
#include "core/toml_canonical.hpp"

namespace ttlsim {
namespace {

// One TOML table of the file: typed reads that record which keys were used, so that unknown keys
// can be reported by finish().
class Section {
 public:
  Section(const toml::table& root, const std::string& name, const std::string& file)
      : name_(name), file_(file) {
    const toml::node_view<const toml::node> node = at_path(root, name);
    if (!node) fail(name_, "missing table", "a table [" + name_ + "]");
    table_ = node.as_table();
    if (!table_) fail(name_, "not a table", "a table [" + name_ + "]");
  }

  // A finite number in [lo, hi], or in (lo, hi] when open_lo.
  double number(const std::string& key, double lo, double hi, const std::string& allowed,
                bool open_lo = false) {
    const toml::node* n = get(key, allowed);
    const std::optional<double> v = n->value<double>();
    if (!v || n->is_boolean()) fail(full(key), "not a number", allowed);
    if (!std::isfinite(*v) || *v < lo || (open_lo && *v == lo) || *v > hi)
      fail(full(key), "value " + to_string(*v) + " out of range", allowed);
    return *v;
  }
  double positive(const std::string& key, const std::string& unit) {
    return number(key, 0.0, HUGE_VAL, "a finite number > 0 [" + unit + "]", true);
  }
  bool boolean(const std::string& key) {
    const toml::node* n = get(key, "true or false");
    if (!n->is_boolean()) fail(full(key), "not a boolean", "true or false");
    return n->value<bool>().value();
  }
  // Noise levels: zero switches a noise off; negative is an error.
  double noise(const std::string& key, const std::string& unit) {
    return number(key, 0.0, HUGE_VAL, "a finite ASD >= 0 [" + unit + "]");
  }

  // A symmetric positive-definite 3×3 matrix whose principal moments obey the triangle
  // inequality (every rigid body's inertia does).
  Eigen::Matrix3d inertia(const std::string& key) {
    const std::string allowed =
        "a 3x3 array of numbers [kg·m²], symmetric, positive definite, principal moments obeying "
        "I1 + I2 >= I3";
    const toml::node* n = get(key, allowed);
    const toml::array* rows = n->as_array();
    if (!rows || rows->size() != 3) fail(full(key), "not a 3x3 array", allowed);
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i) {
      const toml::array* row = (*rows)[static_cast<std::size_t>(i)].as_array();
      if (!row || row->size() != 3) fail(full(key), "not a 3x3 array", allowed);
      for (int j = 0; j < 3; ++j) {
        const toml::node& e = (*row)[static_cast<std::size_t>(j)];
        const std::optional<double> v = e.value<double>();
        if (!v || e.is_boolean() || !std::isfinite(*v))
          fail(full(key), "entry is not a finite number", allowed);
        m(i, j) = *v;
      }
    }
    const double scale = m.cwiseAbs().maxCoeff();
    if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) fail(full(key), "not symmetric", allowed);
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
    if (!(ev.minCoeff() > 0.0))
      fail(full(key), "not positive definite (smallest eigenvalue " + to_string(ev.minCoeff()) + ")",
           allowed);
    if (ev(0) + ev(1) < ev(2) * (1.0 - 1e-12))
      fail(full(key), "principal moments violate the triangle inequality", allowed);
    return m;
  }

  // Every key present but not read is an error (a typo would otherwise silently use nothing).
  void finish(const std::set<std::string>& subtables = {}) const {
    for (const auto& [k, v] : *table_) {
      const std::string key(k.str());
      if (!used_.count(key) && !subtables.count(key))
        fail(full(key), "unknown key", "one of the documented keys of [" + name_ + "]");
    }
  }

  [[noreturn]] void fail(const std::string& key, const std::string& problem,
                         const std::string& allowed) const {
    throw InputError(file_ + ": key '" + key + "': " + problem + "; allowed: " + allowed);
  }

 private:
  static std::string to_string(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  }
  std::string full(const std::string& key) const { return name_ + "." + key; }
  const toml::node* get(const std::string& key, const std::string& allowed) {
    const toml::node* n = table_->get(key);
    if (!n) fail(full(key), "missing", allowed);
    used_.insert(key);
    return n;
  }

  std::string name_;
  const std::string& file_;
  const toml::table* table_ = nullptr;
  std::set<std::string> used_;
};

}  // namespace

Parameters load_parameters(const std::filesystem::path& path) {
  return parse_parameters(read_parameter_file(path), path.string());
}

std::string read_parameter_file(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string() + ": parameter file not found (or not a regular file)");
  return read_file_bytes(path, "parameter file");
}

Parameters parse_parameters(const std::string& text, const std::string& file) {
  const toml::table root = parse_toml_document(text, file);

  // Top level: our sections, and [dfacs] which control/ parses itself.
  const std::set<std::string> top = {"spacecraft", "mosa", "test_mass", "noise", "dfacs"};
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (!top.count(key))
      throw InputError(file + ": key '" + key +
                       "': unknown key; allowed: one of [spacecraft], [mosa], "
                       "[test_mass], [noise.*], [dfacs]");
  }

  Parameters p;
  p.source = file;

  Section sc(root, "spacecraft", file);
  p.plant.spacecraft.mass = sc.positive("mass", "kg");
  p.plant.spacecraft.inertia = sc.inertia("inertia");
  sc.finish();

  Section mo(root, "mosa", file);
  p.plant.mosa.inertia = mo.inertia("inertia");
  p.plant.mosa.housing_radius = mo.number("housing_radius", 0.0, 10.0, "a number in (0, 10] [m]", true);
  p.plant.mosa.housing_z = mo.number("housing_z", -10.0, 10.0, "a number in [-10, 10] [m]");
  // Up to 1e6 N·m/rad (rad·s): with I ≥ 1 kg·m² anything stiffer is a unit error, and the physics
  // step checks the resulting mode against its rate (dynamics::SpacecraftDynamics).
  p.plant.mosa.hinge_stiffness_theta =
      mo.number("hinge_stiffness_theta", 0.0, 1e6, "a number in [0, 1e6] [N·m/rad]");
  p.plant.mosa.hinge_stiffness_eta =
      mo.number("hinge_stiffness_eta", 0.0, 1e6, "a number in [0, 1e6] [N·m/rad]");
  p.plant.mosa.hinge_damping_theta =
      mo.number("hinge_damping_theta", 0.0, 1e6, "a number in [0, 1e6] [N·m·s/rad]");
  p.plant.mosa.hinge_damping_eta =
      mo.number("hinge_damping_eta", 0.0, 1e6, "a number in [0, 1e6] [N·m·s/rad]");
  p.plant.mosa.hinge_stiffness_phi_common =
      mo.number("hinge_stiffness_phi_common", 0.0, 1e6, "a number in [0, 1e6] [N·m/rad]");
  p.plant.mosa.hinge_damping_phi_common =
      mo.number("hinge_damping_phi_common", 0.0, 1e6, "a number in [0, 1e6] [N·m·s/rad]");
  mo.finish();

  Section tm(root, "test_mass", file);
  p.plant.test_mass.mass = tm.positive("mass", "kg");
  p.plant.test_mass.side = tm.positive("side", "m");
  // |K| beyond 1e-4 s⁻² is two orders above LISA Pathfinder's stiffness: a unit error.
  p.plant.test_mass.stiffness = tm.number("stiffness", -1e-4, 1e-4, "a number in [-1e-4, 1e-4] [1/s²]");
  p.plant.test_mass.coupling = tm.boolean("coupling");
  tm.finish();

  Section se(root, "noise.sensing", file);
  SensingNoise& s = p.sensing;
  s.ifo_x = se.noise("ifo_x", "m/√Hz");
  s.ifo_eta = se.noise("ifo_eta", "rad/√Hz");
  s.ifo_phi = se.noise("ifo_phi", "rad/√Hz");
  s.grs_x = se.noise("grs_x", "m/√Hz");
  s.grs_y = se.noise("grs_y", "m/√Hz");
  s.grs_z = se.noise("grs_z", "m/√Hz");
  s.grs_theta = se.noise("grs_theta", "rad/√Hz");
  s.dws_eta = se.noise("dws_eta", "rad/√Hz");
  s.dws_phi = se.noise("dws_phi", "rad/√Hz");
  se.finish();

  Section ac(root, "noise.actuation", file);
  ActuationNoise& a = p.actuation;
  a.thrust_x = ac.noise("thrust_x", "N/√Hz");
  a.thrust_y = ac.noise("thrust_y", "N/√Hz");
  a.thrust_z = ac.noise("thrust_z", "N/√Hz");
  a.torque_theta = ac.noise("torque_theta", "N·m/√Hz");
  a.torque_eta = ac.noise("torque_eta", "N·m/√Hz");
  a.torque_phi = ac.noise("torque_phi", "N·m/√Hz");
  a.grs_fy = ac.noise("grs_fy", "N/√Hz");
  a.grs_fz = ac.noise("grs_fz", "N/√Hz");
  a.grs_t_theta = ac.noise("grs_t_theta", "N·m/√Hz");
  a.grs_t_eta = ac.noise("grs_t_eta", "N·m/√Hz");
  a.grs_t_phi = ac.noise("grs_t_phi", "N·m/√Hz");
  a.mosa_t_phi = ac.noise("mosa_t_phi", "N·m/√Hz");
  ac.finish();

  Section in(root, "noise.instrument", file);
  InstrumentNoise& n = p.instrument;
  n.laser = in.noise("laser", "Hz/√Hz");
  n.oms_isi = in.noise("oms_isi", "m/√Hz");
  n.oms_tmi = in.noise("oms_tmi", "m/√Hz");
  n.oms_rfi = in.noise("oms_rfi", "m/√Hz");
  n.backlink = in.noise("backlink", "m/√Hz");
  n.testmass = in.noise("testmass", "m/s²/√Hz");
  in.finish();

  // Unknown keys beside the three noise tables (after those, so a misspelt table reads as missing).
  Section(root, "noise", file).finish({"sensing", "actuation", "instrument"});
  return p;
}

std::filesystem::path default_parameter_path() {
  if (const char* f = std::getenv("TTLSIM_PARAMS")) {
    if (!std::filesystem::is_regular_file(f))
      throw InputError(std::string("TTLSIM_PARAMS=") + f + ": parameter file not found");
    return f;
  }
  std::string tried;
  const std::filesystem::path p = find_shipped(std::filesystem::path("params") / "lisa.toml", &tried);
  if (p.empty())
    throw InputError("parameter file not found; looked at: " + tried + " (set TTLSIM_PARAMS to the file)");
  return p;
}

}  // namespace ttlsim
