#include "campaign/sha256.hpp"

#include <openssl/evp.h>

#include <stdexcept>

namespace ttlsim::campaign {

pipeline::Key sha256(std::string_view message) {
  pipeline::Key key;
  unsigned int size = 0;
  if (EVP_Digest(message.data(), message.size(), key.bytes.data(), &size, EVP_sha256(), nullptr) != 1 ||
      size != key.bytes.size())
    throw std::runtime_error("OpenSSL EVP_Digest(SHA-256) failed");
  return key;
}

}  // namespace ttlsim::campaign
