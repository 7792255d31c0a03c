#pragma once
// The project's time-series layout in HDF5 (docs/timeseries-layout.md): a time-series group holds
// attributes `fs` [Hz], `t0` [s] and `size` (samples); each dataset directly inside it is one
// series sampled on that grid, time along the first axis, with a `units` attribute. Per-link
// series use the link names "12", "13", "23", "21", "31", "32" as dataset names.
#include <string>
#include <vector>

#include "core/indexing.hpp"
#include "core/time_grid.hpp"
#include "io/hdf5_file.hpp"

namespace ttlsim::io {

// Create (or update) the group and write its grid attributes.
void write_time_grid(File& f, const std::string& group, const TimeGrid& grid);
// The grid of a time-series group; InputError naming the file and group if fs/t0/size are missing.
TimeGrid read_time_grid(const File& f, const std::string& group);

// One series in a time-series group; its length must equal the group's size.
void write_series(File& f, const std::string& group, const std::string& name, const std::vector<double>& data,
                  const std::string& units);
std::vector<double> read_series(const File& f, const std::string& group, const std::string& name);

// Six per-link series (paper order inside PerMosa, stored by link name).
void write_link_series(File& f, const std::string& group, const PerMosa<std::vector<double>>& data,
                       const std::string& units);
PerMosa<std::vector<double>> read_link_series(const File& f, const std::string& group);

}  // namespace ttlsim::io
