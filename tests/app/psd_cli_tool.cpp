// Helper of the `ttlsim psd` CLI tests (tests/app/CMakeLists.txt):
//   psd_cli_tool make FILE.h5            write the input file (white noise of known ASD, bad cases)
//   psd_cli_tool check FILE UNITS A      check a psd output (CSV or HDF5): units, frequency grid,
//                                        and that the ASD of the white noise is A within 3 %
// The white noise comes from core's ShapedNoise (σ = A·√(fs/2)); the check is the physics of
// white noise (flat one-sided ASD equal to A), not a comparison with the code under test.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/shaped_noise.hpp"
#include "core/time_grid.hpp"
#include "io/hdf5_file.hpp"
#include "io/timeseries.hpp"

using namespace ttlsim;

namespace {

constexpr double fs = 4.0;
constexpr std::size_t n = std::size_t{1} << 18;

std::vector<double> white(double asd, const std::string& name) {
  ShapedNoise noise(NoiseStream({314, 15}, name), PsdShape::white(asd), fs);
  std::vector<double> x(n);
  noise.generate(x);
  return x;
}

int make(const std::string& path) {
  io::File f = io::File::create(path, io::Mode::truncate);
  io::write_time_grid(f, "timeseries/white", TimeGrid::from_rate(0.0, fs, n));
  io::write_series(f, "timeseries/white", "x", white(2e-3, "x"), "m");
  // (N, 3) series with column ASDs 1, 2, 3 Hz/√Hz.
  std::vector<double> xyz(3 * n);
  for (std::size_t c = 0; c < 3; ++c) {
    const std::vector<double> col = white(static_cast<double>(c + 1), "xyz" + std::to_string(c));
    for (std::size_t i = 0; i < n; ++i) xyz[3 * i + c] = col[i];
  }
  f.write("timeseries/white/xyz", xyz.data(), {n, 3}, "Hz");
  f.write("nofs/x", white(1.0, "nofs"), "rad");
  f.write_string("label", "not a number");
  f.close();
  return 0;
}

bool fail(const std::string& why) {
  std::cerr << "check failed: " << why << "\n";
  return false;
}

bool check(const std::vector<double>& f, const std::vector<double>& asd, double level) {
  if (f.size() != asd.size() || f.size() < 100) return fail("too few frequency bins");
  if (f[0] != 0.0) return fail("first frequency is not 0");
  const double df = f[1] - f[0];
  if (std::abs(f.back() - fs / 2.0) > 1e-9) return fail("last frequency is not fs/2");
  for (std::size_t k = 1; k < f.size(); ++k) {
    if (std::abs(f[k] - f[k - 1] - df) > 1e-9 * fs) return fail("frequencies are not evenly spaced");
  }
  // Mean PSD away from DC (mean removal) and Nyquist, √ → ASD of the white noise.
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 4; k + 4 < f.size(); ++k, ++count) sum += asd[k] * asd[k];
  const double measured = std::sqrt(sum / static_cast<double>(count));
  std::cout << "mean ASD " << measured << " (expected " << level << ")\n";
  if (std::abs(measured / level - 1.0) > 0.03) return fail("ASD level off by more than 3 %");
  return true;
}

int check_file(const std::string& path, const std::string& units, double level) {
  std::vector<double> f, asd;
  if (path.size() > 4 && path.substr(path.size() - 4) == ".csv") {
    std::ifstream is(path);
    std::string header;
    std::getline(is, header);
    const std::string expected = "f [Hz],asd [" + units + "]";
    if (header != expected) return fail("header '" + header + "', expected '" + expected + "'"), 1;
    std::string line;
    while (std::getline(is, line)) {
      std::istringstream ls(line);
      double a = 0, b = 0;
      char comma = 0;
      if (!(ls >> a >> comma >> b) || comma != ',') return fail("bad line '" + line + "'"), 1;
      f.push_back(a);
      asd.push_back(b);
    }
  } else {
    const io::File h = io::File::open(path, io::Mode::read);
    f = h.read_vector("f");
    asd = h.read_vector("asd");
    if (h.units("f") != "Hz") return fail("units of f are '" + h.units("f") + "'"), 1;
    if (h.units("asd") != units) return fail("units of asd are '" + h.units("asd") + "'"), 1;
  }
  return check(f, asd, level) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if (a.size() == 2 && a[0] == "make") return make(a[1]);
    if (a.size() == 4 && a[0] == "check") return check_file(a[1], a[2], std::atof(a[3].c_str()));
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: psd_cli_tool make FILE.h5 | check FILE UNITS ASD\n";
  return 1;
}
