#include "orbits/oem_orbits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/read_file.hpp"

namespace ttlsim::orbits {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long long days_from_civil(long long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

struct Epoch {
  long long day = 0;  // days since 1970-01-01 in the epoch's own time scale
  double sec = 0.0;   // seconds of that day
};

Epoch parse_epoch(const std::string& text) {
  const std::string s = trim(text);
  auto bad = [&] {
    return InputError("epoch '" + s +
                      "' is not of the form YYYY-MM-DDThh:mm:ss[.f] or YYYY-DDDThh:mm:ss[.f]");
  };
  const auto tpos = s.find('T');
  if (tpos == std::string::npos) throw bad();
  const std::string date = s.substr(0, tpos);
  std::string time = s.substr(tpos + 1);
  if (!time.empty() && time.back() == 'Z') time.pop_back();
  int y = 0, mo = 0, d = 0, doy = 0, hh = 0, mm = 0;
  char tail = 0;
  long long day;
  if (std::sscanf(date.c_str(), "%d-%d-%d%c", &y, &mo, &d, &tail) == 3) {
    if (mo < 1 || mo > 12 || d < 1 || d > 31) throw bad();
    day = days_from_civil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d));
  } else if (std::sscanf(date.c_str(), "%d-%d%c", &y, &doy, &tail) == 2 && date.size() == 8) {
    if (doy < 1 || doy > 366) throw bad();
    day = days_from_civil(y, 1, 1) + doy - 1;
  } else {
    throw bad();
  }
  if (time.size() < 8 || time[2] != ':' || time[5] != ':') throw bad();
  hh = std::atoi(time.substr(0, 2).c_str());
  mm = std::atoi(time.substr(3, 2).c_str());
  char* end = nullptr;
  const std::string secs = time.substr(6);
  const double ss = std::strtod(secs.c_str(), &end);
  if (end == secs.c_str() || *end != '\0' || hh > 23 || mm > 59 || !(ss >= 0.0 && ss < 61.0)) throw bad();
  return {day, hh * 3600.0 + mm * 60.0 + ss};
}

// Rotation from EME2000 (equatorial) to ecliptic axes: R_x(ε) with ε = 84381.406″ (IAU 2006).
Mat3 equatorial_to_ecliptic() {
  const double eps = 84381.406 / 3600.0 * constants::pi / 180.0;
  Mat3 r;
  r << 1, 0, 0, 0, std::cos(eps), std::sin(eps), 0, -std::sin(eps), std::cos(eps);
  return r;
}

}  // namespace

double seconds_between(const std::string& reference, const std::string& epoch) {
  const Epoch r = parse_epoch(reference), e = parse_epoch(epoch);
  return static_cast<double>(e.day - r.day) * 86400.0 + (e.sec - r.sec);
}

OemEphemeris read_oem(const std::string& path, const std::string& reference_epoch) {
  return parse_oem(read_oem_text(path), path, reference_epoch);
}

std::string read_oem_text(const std::string& path) { return read_file_bytes(path, "OEM file"); }

OemEphemeris parse_oem(const std::string& text, const std::string& path, const std::string& reference_epoch) {
  std::istringstream in(text);
  OemEphemeris eph;
  eph.path = path;
  std::string line;
  int line_no = 0;
  bool in_meta = false, in_cov = false, have_version = false;
  auto err = [&](const std::string& what) {
    return InputError("OEM file '" + path + "', line " + std::to_string(line_no) + ": " + what);
  };
  auto same_or_set = [&](std::string& field, const std::string& value, const std::string& key) {
    if (!field.empty() && field != value)
      throw err(key + " changes between segments ('" + field + "' → '" + value +
                "'); one value per file is supported");
    field = value;
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = trim(line);
    if (s.empty() || s.rfind("COMMENT", 0) == 0) continue;
    if (s == "META_START") {
      in_meta = true;
      continue;
    }
    if (s == "META_STOP") {
      in_meta = false;
      continue;
    }
    if (s == "COVARIANCE_START") {
      in_cov = true;
      continue;
    }
    if (s == "COVARIANCE_STOP") {
      in_cov = false;
      continue;
    }
    if (in_cov) continue;
    const auto eq = s.find('=');
    if (eq != std::string::npos) {
      const std::string key = trim(s.substr(0, eq)), value = trim(s.substr(eq + 1));
      if (key == "CCSDS_OEM_VERS") {
        if (value != "1.0" && value != "2.0" && value != "3.0")
          throw err("unsupported CCSDS_OEM_VERS = " + value);
        have_version = true;
      } else if (in_meta) {
        if (key == "OBJECT_NAME") same_or_set(eph.object_name, value, key);
        if (key == "CENTER_NAME") same_or_set(eph.center_name, value, key);
        if (key == "REF_FRAME") same_or_set(eph.ref_frame, value, key);
        if (key == "TIME_SYSTEM") same_or_set(eph.time_system, value, key);
        if (key == "INTERPOLATION") eph.interpolation = value;
        if (key == "INTERPOLATION_DEGREE") eph.interpolation_degree = std::atoi(value.c_str());
      }
      continue;
    }
    if (in_meta) throw err("unexpected line inside META_START/META_STOP: '" + s + "'");
    if (!have_version) throw err("data before the CCSDS_OEM_VERS header line (not an OEM file?)");
    // Data line: epoch x y z vx vy vz [ax ay az] in km, km/s, km/s².
    std::istringstream ls(s);
    std::string epoch;
    ls >> epoch;
    std::vector<double> vals;
    std::string tok;
    while (ls >> tok) {
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(d)) throw err("'" + tok + "' is not a number");
      vals.push_back(d);
    }
    if (vals.size() != 6 && vals.size() != 9)
      throw err("a data line needs an epoch and 6 or 9 numbers (km, km/s[, km/s²]), found " +
                std::to_string(vals.size()));
    double t;
    try {
      t = seconds_between(reference_epoch, epoch);
    } catch (const InputError& e) {
      throw err(e.what());
    }
    if (!eph.t.empty() && !(t > eph.t.back())) throw err("epoch " + epoch + " is not after the previous one");
    if (!eph.x.empty() && (vals.size() == 9) != (!eph.a.empty()))
      throw err("some data lines have accelerations and others do not");
    eph.t.push_back(t);
    eph.x.emplace_back(1e3 * vals[0], 1e3 * vals[1], 1e3 * vals[2]);
    eph.v.emplace_back(1e3 * vals[3], 1e3 * vals[4], 1e3 * vals[5]);
    if (vals.size() == 9) eph.a.emplace_back(1e3 * vals[6], 1e3 * vals[7], 1e3 * vals[8]);
  }
  if (!have_version) throw InputError("OEM file '" + path + "': no CCSDS_OEM_VERS line (not an OEM file?)");
  if (eph.t.empty()) throw InputError("OEM file '" + path + "': no ephemeris data lines");
  return eph;
}

OemOrbits::OemOrbits(std::array<OemEphemeris, 3> eph, const OemOptions& options)
    : GeometricLtt(options.shapiro) {
  if (options.frame == OemFrame::ecliptic) rot_ = equatorial_to_ecliptic();
  t_begin_ = -std::numeric_limits<double>::infinity();
  t_end_ = std::numeric_limits<double>::infinity();
  for (int sc = 1; sc <= 3; ++sc) {
    OemEphemeris& e = eph[static_cast<std::size_t>(sc - 1)];
    const std::string where = "OEM file '" + e.path + "' (spacecraft " + std::to_string(sc) + ")";
    if (e.time_system != "TCB")
      throw InputError(where + ": TIME_SYSTEM = '" + e.time_system +
                       "'; TCB is required (no time-scale conversion is done)");
    if (e.center_name != "SUN")
      throw InputError(where + ": CENTER_NAME = '" + e.center_name + "'; SUN is required");
    if (e.ref_frame != "EME2000" && e.ref_frame != "ICRF")
      throw InputError(where + ": REF_FRAME = '" + e.ref_frame + "'; EME2000 or ICRF is required");
    if (e.t.size() < options.lagrange_points)
      throw InputError(where + ": " + std::to_string(e.t.size()) + " samples, at least " +
                       std::to_string(options.lagrange_points) + " needed");
    std::vector<double> y(3 * e.t.size());
    for (std::size_t k = 0; k < e.t.size(); ++k) {
      const Vec3 r = rot_ * e.x[k];
      for (int c = 0; c < 3; ++c) y[3 * k + static_cast<std::size_t>(c)] = r[c];
    }
    poly_.sc(sc) = PiecewisePoly::lagrange(e.t, y, 3, options.lagrange_points);
    t_begin_ = std::max(t_begin_, e.t.front());
    t_end_ = std::min(t_end_, e.t.back());
    eph_.sc(sc) = std::move(e);
  }
  if (!(t_end_ > t_begin_)) throw InputError(description() + ": the three files share no common time range");
}

OemOrbits OemOrbits::from_files(const std::array<std::string, 3>& paths, const OemOptions& options,
                                const std::string& reference_epoch) {
  return from_texts({read_oem_text(paths[0]), read_oem_text(paths[1]), read_oem_text(paths[2])}, paths,
                    options, reference_epoch);
}

OemOrbits OemOrbits::from_texts(const std::array<std::string, 3>& texts,
                                const std::array<std::string, 3>& names, const OemOptions& options,
                                const std::string& reference_epoch) {
  return OemOrbits(
      {parse_oem(texts[0], names[0], reference_epoch), parse_oem(texts[1], names[1], reference_epoch),
       parse_oem(texts[2], names[2], reference_epoch)},
      options);
}

std::string OemOrbits::description() const {
  return "OEM orbits ('" + eph_.sc(1).path + "', '" + eph_.sc(2).path + "', '" + eph_.sc(3).path + "')";
}

State OemOrbits::eval(int sc, double t) const {
  State s;
  poly_.sc(sc).eval(t, 0, 3, s.x.data(), s.v.data(), s.a.data());
  return s;
}

State OemOrbits::state(int sc, double t) const {
  if (sc < 1 || sc > 3)
    throw Error(description() + ": spacecraft index " + std::to_string(sc) + " not in 1..3");
  check_time(t, "spacecraft state");
  return eval(sc, t);
}

State OemOrbits::light_time_state(int sc, double t) const {
  if (!(t >= t_begin_ - emission_margin && t <= t_end_)) check_time(t, "emitter state");
  State s;  // the same pieces as eval(), without the acceleration
  poly_.sc(sc).eval(t, 0, 3, s.x.data(), s.v.data());
  return s;
}

}  // namespace ttlsim::orbits
