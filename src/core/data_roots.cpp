#include "core/data_roots.hpp"

#include <string>
#include <system_error>

namespace ttlsim {

std::vector<std::filesystem::path> data_roots() {
  std::vector<std::filesystem::path> roots;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path share = exe.parent_path().parent_path() / "share" / "ttlsim";
    if (std::filesystem::is_directory(share, ec)) roots.push_back(share);
  }
  roots.push_back(TTLSIM_SOURCE_TREE);  // set by src/core/CMakeLists.txt

  return roots;
}

std::filesystem::path find_shipped(const std::filesystem::path& relative, std::string* tried) {
  for (const auto& root : data_roots()) {
    std::error_code ec;
    if (std::filesystem::exists(root / relative, ec)) return root / relative;
    if (tried) *tried += (tried->empty() ? "" : ", ") + (root / relative).string();
  }
  return {};
}

}  // namespace ttlsim
