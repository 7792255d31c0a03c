#include "campaign/journal.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "campaign/provenance.hpp"
#include "core/error.hpp"

namespace ttlsim::campaign {

std::string journal_path(const std::string& results_path) { return results_path + ".journal"; }
std::string lock_path(const std::string& results_path) { return results_path + ".lock"; }
std::string log_dir(const std::string& results_path) { return results_path + ".logs"; }

Journal::Journal(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path + ": cannot open the journal for writing: " + std::strerror(errno));
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const nlohmann::json& entry, bool sync) { append_all({entry}, sync); }

namespace {
std::string write_failure(const std::string& path, const char* what, int err) {
  std::string msg = path + ": journal " + what + " failed: " + std::strerror(err);
  if (err == ENOSPC || err == EDQUOT || err == EFBIG)
    msg +=
        " (the disk is full or a quota or file-size limit was reached: free space or raise the limit, "
        "then rerun with --resume; finished tasks are kept)";
  return msg;
}
}  // namespace

void Journal::append_all(const std::vector<nlohmann::json>& entries, bool sync) {
  std::string text;
  for (const auto& e : entries) text += e.dump() + "\n";
  const off_t start = ::lseek(fd_, 0, SEEK_END);
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      // Best effort: a partial line left behind is cut off by the next run (repair_journal_tail).
      if (start >= 0 && ::ftruncate(fd_, start) != 0)
        spdlog::warn("{}: could not cut off a partial line", path_);
      throw Error(write_failure(path_, "write", err));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (sync && ::fsync(fd_) != 0) throw Error(write_failure(path_, "fsync", errno));
}

std::uintmax_t repair_journal_tail(const std::string& path, const JournalContent& content) {
  if (!content.exists || content.size <= content.valid_bytes) return 0;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  const bool ok =
      fd >= 0 && ::ftruncate(fd, static_cast<off_t>(content.valid_bytes)) == 0 && ::fsync(fd) == 0;
  const int err = errno;
  if (fd >= 0) ::close(fd);
  if (!ok) throw Error(write_failure(path, "repair", err));
  const std::uintmax_t cut = content.size - content.valid_bytes;
  spdlog::warn(
      "{}: cut off a torn last record ({} bytes; the process writing it died or the disk filled); "
      "its task, if any, is run again",
      path, cut);
  return cut;
}

JournalContent read_journal(const std::string& path) {
  JournalContent c;
  std::ifstream in(path, std::ios::binary);
  if (!in) return c;
  c.exists = true;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // A last line without its newline is a torn write.
  in.clear();
  in.seekg(0, std::ios::end);
  const auto size = static_cast<long long>(in.tellg());
  c.size = static_cast<std::uintmax_t>(size);
  bool last_complete = true;
  if (size > 0) {
    in.seekg(size - 1);
    last_complete = in.get() == '\n';
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool last = i + 1 == lines.size();
    if (last && !last_complete) break;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(lines[i]);
    } catch (const nlohmann::json::exception&) {
      if (last) break;
      throw Error(path + ":" + std::to_string(i + 1) + ": damaged journal line");
    }
    c.valid_bytes += lines[i].size() + 1;
    const std::string type = j.value("type", "");
    if (type == "run") {
      c.runs.push_back(j);
    } else if (type == "dispatch") {
      for (const auto& k : j.at("keys")) ++c.dispatches[k.get<std::string>()];
    } else if (type == "task") {
      TaskRecord r = record_from_json(j);
      c.tasks[r.task_key] = std::move(r);
    } else if (type == "end") {
      c.ends.push_back(j);
    } else {
      throw Error(path + ":" + std::to_string(i + 1) + ": unknown journal entry type '" + type + "'");
    }
  }
  return c;
}

ResultsLock::ResultsLock(const std::string& results_path) {
  const std::string path = lock_path(results_path);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path + ": cannot create the lock file: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK) {
      const std::string why = std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      throw InputError(path + ": cannot lock: " + why +
                       " (the file system does not support flock; on Lustre mount with -o flock)");
    }
    std::string holder(256, '\0');
    const ssize_t n = ::pread(fd_, holder.data(), holder.size(), 0);
    holder.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!holder.empty() && holder.back() == '\n') holder.pop_back();
    ::close(fd_);
    fd_ = -1;
    throw InputError(results_path + ": another campaign run holds the lock " + path +
                     (holder.empty() ? "" : " (" + holder + ")") + "; wait for it to end or stop it first");
  }
  const std::string me = "pid " + std::to_string(::getpid()) + " on " + host_name() + "\n";
  // The holder text is informative only; the flock is what excludes other runs.
  const bool wrote =
      ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) == static_cast<ssize_t>(me.size());
  if (!wrote) spdlog::warn("{}: could not record the lock holder", path);
}

ResultsLock::~ResultsLock() {
  if (fd_ >= 0) {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
}

}  // namespace ttlsim::campaign
