#pragma once
// Provenance recorded in every results file (root attributes, results-schema/README.md).
#include <string>

namespace ttlsim::campaign {

std::string code_version();      // "ttlsim 0.1.0 (git <rev>)"
std::string compiler_id();       // compiler and version
std::string build_flags();       // build type and C++ flags
std::string library_versions();  // HDF5, MPI
std::string rng_scheme();
std::string utc_now();  // ISO 8601, seconds
std::string host_name();

}  // namespace ttlsim::campaign
