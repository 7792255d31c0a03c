#include "core/read_file.hpp"

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace ttlsim {

std::string read_file_bytes(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path))
    throw InputError(what + " not found or unreadable: '" + path.string() + "'");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace ttlsim
