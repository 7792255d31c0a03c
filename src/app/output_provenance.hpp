#pragma once
// What every file a command writes says about how it was made (root attributes): the resolved
// parameter text and its SHA-256, the code version, the noise generator and the noise key.
#include <string>

#include "io/hdf5_file.hpp"
#include "pipeline/task_spec.hpp"

namespace ttlsim::app {

void write_provenance(io::File& f, const std::string& command, const std::string& parameters,
                      const pipeline::Key& noise_key);

}  // namespace ttlsim::app
