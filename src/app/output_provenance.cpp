#include "app/output_provenance.hpp"

#include "campaign/provenance.hpp"
#include "campaign/sha256.hpp"
#include "core/noise_stream.hpp"

namespace ttlsim::app {

void write_provenance(io::File& f, const std::string& command, const std::string& parameters,
                      const pipeline::Key& noise_key) {
  f.set_attr("/", "generator", command);
  f.set_attr("/", "parameters", parameters);
  f.set_attr("/", "parameters_sha256", campaign::sha256(parameters).hex());
  f.set_attr("/", "code_version", campaign::code_version());
  f.set_attr("/", "noise_generator", std::string(noise_generator_id));
  f.set_attr("/", "noise_key", noise_key.hex());
}

}  // namespace ttlsim::app
