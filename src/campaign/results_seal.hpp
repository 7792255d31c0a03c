#pragma once
// The integrity seal of a results file (results-schema/README.md, "Integrity"): the HDF5 user block
// (the file's first bytes, which HDF5 itself never reads) holds a text manifest written after the
// file is complete:
//   ttlsim-results-seal 1
//   file <sha256 of every byte after the user block>
//   <offset> <bytes> <sha256> <dataset path>     one line per dataset (its contiguous raw data)
//   end <sha256 of the lines above>
// Readers check it with plain file reads *before* HDF5 decodes anything, so flipped bytes are
// named (the dataset, or the HDF5 metadata outside every dataset) instead of being decoded.
#include <cstddef>
#include <string>
#include <vector>

#include "io/hdf5_file.hpp"

namespace ttlsim::campaign {

// User block size to create a results file with: room for the manifest of up to n_datasets
// datasets whose paths are at most max_path bytes long (a power of two ≥ 512, as HDF5 requires).
std::size_t seal_size(std::size_t n_datasets, std::size_t max_path);

struct SealEntry {
  std::string path;
  unsigned long long offset = 0, bytes = 0;
  std::string sha256;
};

// Every dataset reachable by hard links (external links to bulk files are not followed), with
// the location and checksum of its raw data. f must be open; call after every write.
std::vector<SealEntry> seal_entries(const io::File& f);

// Write the user block with the manifest, then the file image (io::File::image, which starts at the
// superblock), to path, and fsync it.
void write_sealed(const std::string& path, const std::string& image, std::size_t user_block,
                  const std::vector<SealEntry>& entries);

struct SealCheck {
  bool sealed = false;                // the file has a user block (schema version ≥ 2 files must)
  std::vector<std::string> problems;  // at most one line: the damaged datasets, or damage outside them
};
// Verify the seal of the file at path with plain reads (no HDF5). A file starting with HDF5's
// signature has no user block (schema version 1): not sealed, no problem.
SealCheck check_seal(const std::string& path);

// Open a results file for reading after checking its seal: a damaged file is an InputError naming
// the first damaged dataset; a file without seal (schema version 1) is opened as it is.
io::File open_results(const std::string& path);

}  // namespace ttlsim::campaign
