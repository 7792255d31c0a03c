#include "campaign/results_seal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "campaign/sha256.hpp"
#include "core/error.hpp"

namespace ttlsim::campaign {

namespace {

constexpr const char* seal_magic = "ttlsim-results-seal 1";
const std::string hdf5_signature = "\x89HDF\r\n\x1a\n";

// The bytes [offset, offset + n) of a file; shorter when the file ends before.
std::string read_bytes(std::ifstream& in, unsigned long long offset, unsigned long long n) {
  std::string buf(n, '\0');
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(buf.data(), static_cast<std::streamsize>(n));
  buf.resize(static_cast<std::size_t>(in.gcount()));
  return buf;
}

herr_t collect_dataset(hid_t group, const char* name, const H5L_info_t* info, void* data) {
  if (info->type == H5L_TYPE_HARD) {
    io::Handle obj(H5Oopen(group, name, H5P_DEFAULT));
    if (obj.valid() && H5Iget_type(obj.get()) == H5I_DATASET)
      static_cast<std::vector<std::string>*>(data)->push_back(name);
  }
  return 0;
}

}  // namespace

std::size_t seal_size(std::size_t n_datasets, std::size_t max_path) {
  // Header lines, then per dataset: two 20-digit numbers, 64 hex digits, the path, separators.
  const std::size_t need = 128 + n_datasets * (20 + 1 + 20 + 1 + 64 + 1 + max_path + 1);
  std::size_t size = 512;
  while (size < need) size *= 2;
  return size;
}

std::vector<SealEntry> seal_entries(const io::File& f) {
  std::vector<std::string> paths;
  if (H5Lvisit(f.id(), H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &paths) < 0)
    throw Error(f.path() + ": cannot list the datasets to seal");
  std::vector<SealEntry> out;
  for (const auto& path : paths) {
    io::Handle ds(H5Dopen2(f.id(), path.c_str(), H5P_DEFAULT));
    io::Handle type(H5Dget_type(ds.get()));
    io::Handle space(H5Dget_space(ds.get()));
    const auto n =
        static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())) * H5Tget_size(type.get());
    const haddr_t offset = H5Dget_offset(ds.get());
    if (n == 0 || offset == HADDR_UNDEF) continue;  // no raw data to protect
    // The stored bytes as they are in the file (the file's own type: no conversion).
    std::string raw(n, '\0');
    if (H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) < 0)
      throw Error(f.path() + ": cannot read dataset " + path + " back to seal it");
    out.push_back({path, static_cast<unsigned long long>(offset), n, sha256(raw).hex()});
  }
  return out;
}

void write_sealed(const std::string& path, const std::string& image, std::size_t user_block,
                  const std::vector<SealEntry>& entries) {
  // The image starts at the superblock: the user block goes in front of it.
  std::ostringstream text;
  text << seal_magic << "\nfile " << sha256(image).hex() << "\n";
  for (const auto& e : entries)
    text << e.offset << " " << e.bytes << " " << e.sha256 << " " << e.path << "\n";
  std::string bytes = text.str();
  bytes += "end " + sha256(bytes).hex() + "\n";
  if (bytes.size() > user_block)
    throw Error(path + ": the integrity seal (" + std::to_string(bytes.size()) +
                " bytes) does not fit the user block of " + std::to_string(user_block) + " bytes");
  bytes.resize(user_block, '\0');
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  bool ok = fd >= 0;
  const std::string* parts[] = {&bytes, &image};
  for (const std::string* part : parts)
    for (std::size_t done = 0; ok && done < part->size();) {
      const ssize_t n = ::write(fd, part->data() + done, part->size() - done);
      if (n < 0 && errno == EINTR) continue;
      ok = n > 0;
      if (ok) done += static_cast<std::size_t>(n);
    }
  ok = ok && ::fsync(fd) == 0;
  const int err = errno;
  if (fd >= 0) ::close(fd);
  if (!ok) {
    std::string msg = path + ": cannot write the results file: " + std::strerror(err);
    if (err == ENOSPC || err == EDQUOT || err == EFBIG)
      msg +=
          " (the disk is full or a quota or file-size limit was reached: free space or raise the limit, "
          "then rerun with --resume; the journal keeps every finished task)";
    throw Error(msg);
  }
}

SealCheck check_seal(const std::string& path) {
  SealCheck c;
  std::ifstream in(path, std::ios::binary);
  if (!in) return c;  // opening it reports the missing file
  const std::string head = read_bytes(in, 0, 512);
  if (head.rfind(hdf5_signature, 0) == 0) return c;  // no user block: schema version 1
  c.sealed = true;
  auto damaged = [&](const std::string& what) {
    c.problems.push_back(path + ": damaged: " + what + "; the results file is corrupted");
    return c;
  };
  if (head.rfind(seal_magic, 0) != 0)
    return damaged("its first bytes are neither HDF5's signature nor the integrity seal");
  // The user block is the power of two HDF5 finds the superblock at; the manifest ends at its first NUL.
  unsigned long long ub = 512;
  while (read_bytes(in, ub, 8) != hdf5_signature)
    if ((ub *= 2) > (1ULL << 40)) return damaged("no HDF5 superblock after the integrity seal");
  std::string block = read_bytes(in, 0, ub);
  const auto text_end = std::min(block.find('\0'), block.size());
  const bool padded = block.find_first_not_of('\0', text_end) == std::string::npos;
  block.resize(text_end);
  const auto last = block.rfind("end ");
  if (!padded || last == std::string::npos ||
      block.compare(last + 4, 64, sha256(block.substr(0, last)).hex()) != 0)
    return damaged("the integrity seal in its first bytes does not match its own SHA-256");
  std::istringstream lines(block.substr(0, last));
  std::string line, file_hash;
  std::getline(lines, line);
  std::getline(lines, line);
  file_hash = line.substr(line.rfind(' ') + 1);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<unsigned long long>(in.tellg());
  std::vector<std::string> bad;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    SealEntry e;
    fields >> e.offset >> e.bytes >> e.sha256 >> std::ws;
    std::getline(fields, e.path);
    if (sha256(read_bytes(in, e.offset, e.bytes)).hex() != e.sha256) bad.push_back("'" + e.path + "'");
  }
  if (bad.size() == 1) return damaged("dataset " + bad[0] + " does not match its SHA-256");
  if (!bad.empty()) {
    std::string list;
    for (const auto& b : bad) list += (list.empty() ? "" : ", ") + b;
    return damaged(std::to_string(bad.size()) + " datasets do not match their SHA-256: " + list);
  }
  if (sha256(read_bytes(in, ub, size - ub)).hex() != file_hash)
    return damaged(
        "bytes outside every dataset (HDF5 metadata or attributes) do not match the file's SHA-256");
  return c;
}

io::File open_results(const std::string& path) {
  const SealCheck c = check_seal(path);
  if (!c.problems.empty()) throw InputError(c.problems.front());
  return io::File::open(path);
}

}  // namespace ttlsim::campaign
