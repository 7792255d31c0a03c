#include "closedloop/simulation_config.hpp"

#include <fstream>
#include <sstream>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace ttlsim::closedloop {

namespace {

// Sets the dotted key of "a.b.c=value" in t, creating tables on the way; value is a TOML literal.
void apply_override(toml::table& t, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(source + ": --set '" + assignment +
                     "' must be key=value (dotted key, TOML literal value)");
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    throw InputError(source + ": --set " + key + ": value '" + value +
                     "' is not a TOML literal (strings need quotes, e.g. orbits.kind=\"static\")");
  }
  toml::table* node = &t;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError(source + ": --set '" + key + "': empty key component");
    if (dot == std::string::npos) {
      node->insert_or_assign(part, *parsed.get("v"));
      return;
    }
    if (!node->contains(part)) node->insert(part, toml::table{});
    node = (*node)[part].as_table();
    if (node == nullptr) throw InputError(source + ": --set '" + key + "': '" + part + "' is not a table");
    start = dot + 1;
  }
}

double number(const toml::node& n, const std::string& where, const std::string& key, double lo, double hi,
              bool lo_open) {
  if (!n.is_number()) throw InputError(where + ": key '" + key + "' must be a number");
  const double v = n.value<double>().value();
  if (!(lo_open ? v > lo : v >= lo) || !(v <= hi))
    throw InputError(where + ": " + key + " = " + std::to_string(v) + " outside the allowed range " +
                     (lo_open ? "(" : "[") + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

}  // namespace

SimulationConfig parse_simulation_config(std::string_view text, const std::filesystem::path& base_dir,
                                         const std::string& source,
                                         const std::vector<std::string>& overrides) {
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << source << ": " << e.description() << " (line " << e.source().begin.line << ")";
    throw InputError(m.str());
  }
  for (const std::string& o : overrides) apply_override(t, o, source);

  SimulationConfig c;
  c.source = source;
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    if (key == "duration") {
      c.duration = number(node, source, key, 0.0, 10.0 * constants::sidereal_year, true);
    } else if (key == "params") {
      if (!node.is_string()) throw InputError(source + ": key 'params' must be a string (a file path)");
      const std::filesystem::path p(node.value<std::string>().value());
      c.params = p.is_absolute() ? p : base_dir / p;
    } else if (key == "dws_noise") {
      c.dws_noise = number(node, source, key, 0.0, 1e-3, false);
    } else if (key == "noise") {
      if (!node.is_boolean()) throw InputError(source + ": key 'noise' must be true or false");
      c.noise = node.value<bool>().value();
    } else if (key == "orbit_step") {
      c.orbit_step = number(node, source, key, 0.0, 1e5, true);
    } else if (key == "spectra_navg") {
      if (!node.is_integer()) throw InputError(source + ": key 'spectra_navg' must be an integer");
      const auto v = node.value<std::int64_t>().value();
      if (v < 1 || v > 100000)
        throw InputError(source + ": spectra_navg = " + std::to_string(v) +
                         " outside the allowed range [1, 100000]");
      c.spectra_navg = static_cast<int>(v);
    } else if (key == "orbits") {
      if (!node.is_table()) throw InputError(source + ": key 'orbits' must be a table");
      c.orbits = orbits::orbits_config_from_toml(*node.as_table(), base_dir, source + " [orbits]");
    } else {
      throw InputError(source + ": unknown key '" + key +
                       "' (allowed: duration, params, dws_noise, noise, orbit_step, spectra_navg, [orbits])");
    }
  }
  return c;
}

SimulationConfig load_simulation_config(const std::filesystem::path& file,
                                        const std::vector<std::string>& overrides) {
  std::ifstream in(file);
  if (!in) throw InputError("simulation config " + file.string() + ": cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_simulation_config(ss.str(), file.parent_path(), file.string(), overrides);
}

}  // namespace ttlsim::closedloop
