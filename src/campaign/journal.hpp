#pragma once
// The journal beside the results file (<results>.journal): the campaign's durable record, since
// HDF5 has no journaling. One JSON object per line, appended by rank 0 only:
//   {"type":"run", ...}       an invocation starts (spec text, versions, mode)
//   {"type":"dispatch", ...}  a work unit was handed to a worker (counts attempts; not fsync'd)
//   {"type":"task", ...}      a task finished (done or failed) — written and fsync'd before the
//                             campaign counts it, so it survives kill -9 of the whole job
//   {"type":"end", ...}       an invocation ended normally
// A torn last line (the process died, the disk filled or a size limit was hit while writing it)
// is ignored on reading, and a run cuts it off (repair_journal_tail) before appending; damage
// anywhere else is an error. The results file is rendered from the journal at the end of every run.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/record.hpp"

namespace ttlsim::campaign {

class Journal {
 public:
  explicit Journal(const std::string& path);  // opens for appending, creating it if missing
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  ~Journal();
  // Append one line; with sync, fsync before returning. A failed write is cut back off the file
  // (as far as the file system allows) and raises an Error naming the cause.
  void append(const nlohmann::json& entry, bool sync);
  // Several lines in one write and one fsync (group commit of one worker message).
  void append_all(const std::vector<nlohmann::json>& entries, bool sync);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

struct JournalContent {
  std::vector<nlohmann::json> runs;         // "run" entries in order
  std::map<std::string, TaskRecord> tasks;  // last record per task key
  std::map<std::string, int> dispatches;    // task key → times dispatched (all runs)
  std::vector<nlohmann::json> ends;         // "end" entries
  bool exists = false;
  std::uintmax_t size = 0;         // bytes in the file
  std::uintmax_t valid_bytes = 0;  // bytes up to the end of the last complete line
};

// Read a journal; a missing file gives an empty content with exists = false.
JournalContent read_journal(const std::string& path);

// Cut a torn last line (size > valid_bytes) off the journal and fsync it, so the next record starts
// on a line of its own. Only the holder of the results lock may call it. Returns the bytes removed.
std::uintmax_t repair_journal_tail(const std::string& path, const JournalContent& content);

std::string journal_path(const std::string& results_path);
std::string lock_path(const std::string& results_path);
std::string log_dir(const std::string& results_path);

// Exclusive advisory lock (flock) on <results>.lock, held for the life of the object. The kernel
// releases it when the process dies, so a killed run never leaves a stale lock. A second run on
// the same results file gets an InputError naming the holder (pid and host written in the file).
class ResultsLock {
 public:
  explicit ResultsLock(const std::string& results_path);
  ResultsLock(const ResultsLock&) = delete;
  ResultsLock& operator=(const ResultsLock&) = delete;
  ~ResultsLock();

 private:
  int fd_ = -1;
};

}  // namespace ttlsim::campaign
