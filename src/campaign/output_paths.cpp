#include "campaign/output_paths.hpp"

#include <unistd.h>

#include <filesystem>

#include "campaign/bulk_store.hpp"
#include "campaign/journal.hpp"
#include "core/error.hpp"

namespace ttlsim::campaign {

namespace fs = std::filesystem;

void check_output_paths(const std::string& out) {
  if (out.empty()) throw InputError("--out '': must name the results file (e.g. --out results.h5)");
  const fs::path p(out);
  if (out.back() == '/' || fs::is_directory(p))
    throw InputError("--out " + out + ": is a directory; name the results file (e.g. " +
                     (p / "results.h5").lexically_normal().string() + ")");
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw InputError(out + ": output folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(out + ": output folder " + dir.string() + " is not writable");
  struct Sibling {
    std::string path, role;
    bool folder;
  };
  const Sibling siblings[] = {{out, "results file", false},
                              {out + ".tmp", "results file being written", false},
                              {journal_path(out), "journal", false},
                              {lock_path(out), "lock file", false},
                              {bulk_dir(out), "bulk output folder", true},
                              {log_dir(out), "log folder", true}};
  for (const auto& s : siblings) {
    std::error_code ec;
    const auto st = fs::status(s.path, ec);
    if (!fs::exists(st)) continue;
    if (s.folder && !fs::is_directory(st))
      throw InputError(s.path + ": is in the way of the campaign's " + s.role +
                       " (must be a folder or absent)");
    if (!s.folder && !fs::is_regular_file(st))
      throw InputError(s.path + ": is in the way of the campaign's " + s.role +
                       (fs::is_directory(st) ? " (a directory; must be a file or absent)"
                                             : " (must be a regular file or absent)"));
    if (::access(s.path.c_str(), s.folder ? W_OK | X_OK : W_OK) != 0)
      throw InputError(s.path + ": the campaign's " + s.role + " is not writable");
  }
}

}  // namespace ttlsim::campaign
