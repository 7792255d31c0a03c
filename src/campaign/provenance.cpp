#include "campaign/provenance.hpp"

#include <H5public.h>
#include <mpi.h>
#include <unistd.h>

#include <ctime>

namespace ttlsim::campaign {

std::string code_version() { return "ttlsim " TTLSIM_CAMPAIGN_VERSION " (git " TTLSIM_CAMPAIGN_GIT_REV ")"; }
std::string compiler_id() { return TTLSIM_CAMPAIGN_COMPILER; }
std::string build_flags() { return TTLSIM_CAMPAIGN_FLAGS; }

std::string library_versions() {
  unsigned maj = 0, min = 0, rel = 0;
  H5get_libversion(&maj, &min, &rel);
  char mpi[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(mpi, &len);
  std::string m(mpi, static_cast<std::size_t>(len));
  m = m.substr(0, m.find(','));
  return "hdf5 " + std::to_string(maj) + "." + std::to_string(min) + "." + std::to_string(rel) + ", " + m;
}

std::string rng_scheme() {
  return "Random123 Philox4x64-10 keyed by the first 128 bits of the SHA-256 noise key (simulation) or "
         "truth key (true coefficients), counter (index, stream, domain, 0); Gaussians by Random123 "
         "boxmuller";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

}  // namespace ttlsim::campaign
