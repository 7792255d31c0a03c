#include "pipeline/inputs.hpp"

#include <charconv>
#include <cstdlib>

#include "core/data_roots.hpp"
#include "core/error.hpp"
#include "core/read_file.hpp"
#include "core/toml_canonical.hpp"
#include "io/hdf5_file.hpp"
#include "orbits/lisa_orbits_file.hpp"
#include "orbits/oem_orbits.hpp"

namespace ttlsim::pipeline {

namespace {

constexpr const char* esa_files[3] = {"trajectory_out_mida-20deg_cw_sg-2nmss_may_launch_lisa1.oem",
                                      "trajectory_out_mida-20deg_cw_sg-2nmss_may_launch_lisa2.oem",
                                      "trajectory_out_mida-20deg_cw_sg-2nmss_may_launch_lisa3.oem"};
const std::filesystem::path esa_folder = std::filesystem::path("data") / "orbits" / "esa-crema-2p0-trailing";
constexpr const char* sc_names[3] = {"orbits.sc1", "orbits.sc2", "orbits.sc3"};

std::string num(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// The orbit model and every parameter it takes (the files' bytes enter the identity separately).
std::string orbit_model(const orbits::OrbitsConfig& o) {
  if (o.kind == "oem")
    return "oem epoch=" + o.oem_epoch +
           " frame=" + (o.oem_frame == orbits::OemFrame::ecliptic ? "ecliptic" : "file") +
           " shapiro=" + (o.shapiro ? "true" : "false");
  if (o.kind == "lisa-orbits-file") return "lisa-orbits-file epoch=" + (o.epoch ? num(*o.epoch) : "file-t0");
  const auto& k = o.keplerian;
  return o.kind + " arm_length=" + num(k.arm_length) + " semi_major_axis=" + num(k.semi_major_axis) +
         " lambda1=" + num(k.lambda1) + " m1=" + num(k.m1) + " t_init=" + num(k.t_init) +
         " shapiro=" + (o.shapiro ? "true" : "false");
}

// orbits_files must hold exactly n files for this orbits kind.
void require_files(const SimConfig& cfg, std::size_t n) {
  if (cfg.orbits_files.size() != n)
    throw InputError("orbits = \"" + cfg.orbits + "\": key 'orbits_files' holds " +
                     std::to_string(cfg.orbits_files.size()) + " file(s); allowed: " +
                     (n == 0 ? std::string("none (the files belong to orbits = \"oem\" or \"lisa-orbits\")")
                             : std::to_string(n)));
}

}  // namespace

std::filesystem::path esa_orbits_dir(const SimConfig& cfg) {
  std::vector<std::filesystem::path> candidates;
  if (!cfg.orbits_dir.empty()) {
    candidates.push_back(cfg.orbits_dir);
  } else {
    if (const char* env = std::getenv("TTLSIM_ORBITS_DIR")) candidates.emplace_back(env);
    for (const auto& root : data_roots()) candidates.push_back(root / esa_folder);
  }
  std::string tried;
  for (const auto& dir : candidates) {
    bool all = true;
    for (const char* f : esa_files) all = all && std::filesystem::is_regular_file(dir / f);
    if (all) return dir;
    tried += (tried.empty() ? "" : ", ") + dir.string();
  }
  throw InputError("orbits = \"esa-trailing\": the three ESA OEM files (" + std::string(esa_files[0]) +
                   ", …) are not in " + tried + " (set orbits_dir or $TTLSIM_ORBITS_DIR)");
}

orbits::OrbitsConfig orbits_config(const SimConfig& cfg) {
  orbits::OrbitsConfig o;
  if (cfg.orbits == "keplerian" || cfg.orbits == "static") {
    require_files(cfg, 0);
    o.kind = cfg.orbits;
  } else if (cfg.orbits == "esa-trailing") {
    require_files(cfg, 0);
    o.kind = "oem";
    const std::filesystem::path dir = esa_orbits_dir(cfg);
    for (int i = 0; i < 3; ++i) o.oem_paths[static_cast<std::size_t>(i)] = (dir / esa_files[i]).string();
  } else if (cfg.orbits == "oem") {
    require_files(cfg, 3);
    o.kind = "oem";
    for (std::size_t i = 0; i < 3; ++i) o.oem_paths[i] = cfg.orbits_files[i];
  } else {
    require_files(cfg, 1);
    o.kind = "lisa-orbits-file";
    o.path = cfg.orbits_files[0];
  }
  return o;
}

ResolvedInputs resolve_inputs(const SimConfig& cfg) {
  ResolvedInputs in;
  const std::filesystem::path params_file = cfg.params.empty() ? default_parameter_path() : cfg.params;
  const std::string text = read_parameter_file(params_file);
  parse_parameters(text, params_file.string());
  control::parse_dfacs(text, params_file.string());
  in.content["parameters"] = text;
  in.parameters = canonical_toml(text, params_file.string());
  in.identity["parameters"] = in.parameters;

  const orbits::OrbitsConfig o = orbits_config(cfg);
  in.identity["orbits"] = orbit_model(o);
  if (o.kind == "lisa-orbits-file") {
    std::string bytes = read_file_bytes(o.path, "LISA Orbits file (key 'orbits_files')");
    orbits::LisaOrbitsFile(io::File::open_image(bytes, o.path), o.epoch);
    in.identity["orbits.file"] = bytes;
    in.content["orbits.file"] = std::move(bytes);
  }
  if (o.kind == "oem") {
    for (std::size_t i = 0; i < 3; ++i) {
      std::string bytes = orbits::read_oem_text(o.oem_paths[i]);
      orbits::parse_oem(bytes, o.oem_paths[i], o.oem_epoch);
      in.identity[sc_names[i]] = bytes;
      in.content[sc_names[i]] = std::move(bytes);
    }
  }
  return in;
}

Parameters parameters_of(const ResolvedInputs& in) {
  return parse_parameters(in.content.at("parameters"), "parameters");
}

control::DfacsConfig dfacs_of(const ResolvedInputs& in) {
  return control::parse_dfacs(in.content.at("parameters"), "parameters");
}

std::unique_ptr<orbits::Orbits> orbits_of(const SimConfig& cfg, const ResolvedInputs& in, double t0,
                                          double t1) {
  orbits::OrbitsConfig o;
  o.kind = cfg.orbits == "esa-trailing" || cfg.orbits == "oem" ? "oem"
           : cfg.orbits == "lisa-orbits"                       ? "lisa-orbits-file"
                                                               : cfg.orbits;
  if (o.kind == "oem") {
    for (std::size_t i = 0; i < 3; ++i) {
      o.oem_paths[i] = cfg.orbits == "oem" ? cfg.orbits_files.at(i) : esa_files[i];
      o.oem_texts[i] = in.content.at(sc_names[i]);
    }
  }
  if (o.kind == "lisa-orbits-file") {
    o.path = cfg.orbits_files.at(0);
    o.file_image = in.content.at("orbits.file");
  }
  if (in.identity.at("orbits") != orbit_model(o))
    throw InputError("orbits: the resolved orbit inputs are for '" + in.identity.at("orbits") +
                     "', not for orbits = \"" + cfg.orbits + "\"");
  return orbits::make_orbits(o, t0, t1);
}

}  // namespace ttlsim::pipeline
