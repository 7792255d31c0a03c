// `ttlsim tdi FILE.h5 [--out OUT.h5]`: second-generation Michelson X, Y, Z and A, E, T (paper
// Eq. def-tdi-operator; src/tdi) from beatnotes and delays stored in the time-series layout
// (docs/timeseries-layout.md): <group>/isi, rfi, tmi [Hz], delay [s], delay_rate [1], each with
// the six link datasets. The result goes to <group>/tdi (X, Y, Z, A, E, T in Hz, 0 outside the
// valid samples, whose range [valid_first, valid_last) is stored as group attributes) in OUT.h5,
// or in FILE.h5 itself without --out.
#include <spdlog/spdlog.h>

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "campaign/provenance.hpp"
#include "core/error.hpp"
#include "io/hdf5_file.hpp"
#include "io/timeseries.hpp"
#include "tdi/michelson.hpp"

namespace ttlsim::app {

namespace {

struct TdiArgs {
  std::string file;
  std::string out;
  std::string group = "timeseries";
  int order = tdi::Options{}.data_order;
  int delay_order = tdi::Options{}.delay_order;
};

void check_order(int order, const std::string& option) {
  if (order < 1 || order % 2 == 0 || order > 101)
    throw InputError(option + " " + std::to_string(order) + ": the Lagrange order must be odd, 1 … 101");
}

// A per-link group on the reference grid (same fs, t0 and size), all values finite.
PerMosa<std::vector<double>> read_links(const io::File& f, const std::string& group, const TimeGrid& ref,
                                        const std::string& ref_group) {
  const TimeGrid g = io::read_time_grid(f, group);
  if (g.size != ref.size || g.fs() != ref.fs() || g.t0 != ref.t0)
    throw InputError("time-series group '" + group + "' in HDF5 file '" + f.path() +
                     "' has fs = " + std::to_string(g.fs()) + " Hz, t0 = " + std::to_string(g.t0) +
                     " s, size = " + std::to_string(g.size) + "; it must equal the grid of '" + ref_group +
                     "' (fs = " + std::to_string(ref.fs()) + " Hz, t0 = " + std::to_string(ref.t0) +
                     " s, size = " + std::to_string(ref.size) + ")");
  auto links = io::read_link_series(f, group);
  for (Mosa m : all_mosas)
    for (double v : links[m])
      if (!std::isfinite(v))
        throw InputError("dataset '" + group + "/" + std::string(name(m)) + "' in HDF5 file '" + f.path() +
                         "' has a non-finite value");
  return links;
}

void run(const TdiArgs& a) {
  check_order(a.order, "--order");
  check_order(a.delay_order, "--delay-order");
  if (a.out.empty())
    refuse_campaign_results(a.file, "FILE (written in place without --out)");
  else
    refuse_campaign_results(a.out, "--out");
  io::File in = io::File::open(a.file, a.out.empty() ? io::Mode::read_write : io::Mode::read);
  const std::string isi_group = a.group + "/isi";
  const TimeGrid grid = io::read_time_grid(in, isi_group);
  tdi::Beatnotes b;
  b.isi = read_links(in, isi_group, grid, isi_group);
  b.rfi = read_links(in, a.group + "/rfi", grid, isi_group);
  b.tmi = read_links(in, a.group + "/tmi", grid, isi_group);
  tdi::Delays d;
  d.fs = grid.fs();
  d.tau = read_links(in, a.group + "/delay", grid, isi_group);
  d.tau_dot = read_links(in, a.group + "/delay_rate", grid, isi_group);
  for (Mosa m : all_mosas)
    for (std::size_t k = 0; k < grid.size; ++k)
      if (!(d.tau[m][k] >= 0.0) || !(std::abs(d.tau_dot[m][k]) < 1.0))
        throw InputError("link " + std::string(name(m)) + " of '" + a.group + "/delay' or '" + a.group +
                         "/delay_rate' in HDF5 file '" + a.file + "' at sample " + std::to_string(k) +
                         ": tau = " + std::to_string(d.tau[m][k]) + " s, tau_dot = " +
                         std::to_string(d.tau_dot[m][k]) + "; allowed tau >= 0 and |tau_dot| < 1");

  tdi::Options opt;
  opt.data_order = a.order;
  opt.delay_order = a.delay_order;
  const tdi::Michelson xyz = tdi::michelson(b, d, opt);
  if (xyz.last_valid <= xyz.first_valid)
    throw InputError("no sample of TDI is free of edge effects: " + std::to_string(grid.size) +
                     " samples at " + std::to_string(grid.fs()) + " Hz in HDF5 file '" + a.file +
                     "' are shorter than the longest delay chain (about 8 light travel times) plus the " +
                     "interpolation stencils");
  const tdi::Orthogonal aet = tdi::aet(xyz);

  std::optional<io::File> created;
  if (!a.out.empty()) created.emplace(io::File::create(a.out, io::Mode::truncate));
  io::File& out = created ? *created : in;
  const std::string g = a.group + "/tdi";
  if (out.exists(g)) out.remove(g);
  io::write_time_grid(out, g, grid);
  const std::pair<const char*, const std::vector<double>*> series[] = {
      {"X", &xyz.x}, {"Y", &xyz.y}, {"Z", &xyz.z}, {"A", &aet.a}, {"E", &aet.e}, {"T", &aet.t}};
  for (const auto& [label, data] : series) io::write_series(out, g, label, *data, "Hz");
  out.set_attr(g, "valid_first", static_cast<std::int64_t>(xyz.first_valid));
  out.set_attr(g, "valid_last", static_cast<std::int64_t>(xyz.last_valid));
  out.set_attr(g, "lagrange_order_data", opt.data_order);
  out.set_attr(g, "lagrange_order_delay", opt.delay_order);
  out.set_attr(g, "combination", "second-generation Michelson (paper Eq. def-tdi-operator), Doppler delays");
  // What the input says of how it was made travels with the TDI outputs; the code version is ours.
  for (const char* attr : {"parameters", "parameters_sha256", "noise_generator", "noise_key"})
    if (in.has_attr("/", attr)) out.set_attr(g, attr, in.attr_string("/", attr));
  out.set_attr(g, "code_version", campaign::code_version());
  spdlog::info("TDI X, Y, Z, A, E, T of {} samples at {} Hz written to '{}' in {} (valid samples [{}, {}))",
               grid.size, grid.fs(), g, out.path(), xyz.first_valid, xyz.last_valid);
}

}  // namespace

void register_tdi(CLI::App& app) {
  auto args = std::make_shared<TdiArgs>();
  auto* cmd = app.add_subcommand(
      "tdi", "Second-generation TDI X, Y, Z and A, E, T from beatnotes and delays in an HDF5 file");
  cmd->add_option("file", args->file, "HDF5 file in the time-series layout (docs/timeseries-layout.md)")
      ->required();
  cmd->add_option("--out", args->out, "Write the result to this HDF5 file (default: into FILE)");
  cmd->add_option("--group", args->group, "Parent of the isi, rfi, tmi, delay, delay_rate groups")
      ->capture_default_str();
  cmd->add_option("--order", args->order, "Lagrange interpolation order for the data (odd)")
      ->capture_default_str();
  cmd->add_option("--delay-order", args->delay_order, "Lagrange order for the delays at shifted times (odd)")
      ->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace ttlsim::app
