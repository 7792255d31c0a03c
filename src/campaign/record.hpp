#pragma once
// One task's outcome as the journal stores it and as it travels from a worker to rank 0: the
// TaskResult plus bookkeeping. Serialised as one JSON object per line; doubles are written in
// the shortest form that reads back bit-identically (nlohmann::json), NaN and ±Inf as null
// (read back as NaN: the results file only holds finite values or NaN = not available).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/task_result.hpp"

namespace ttlsim::campaign {

enum class TaskStatus : std::int64_t { pending = 0, done = 1, failed = 2 };

// Why a task failed. deterministic: the input or the numerics (InputError, NumericalError, any
// other error of the pipeline); the same inputs fail again, so only --retry-failed reruns it.
// environment: a resource (std::bad_alloc, std::system_error and other I/O failures, a failed
// bulk-file write, an expired time budget); --resume reruns it.
enum class FailureClass { none, deterministic, environment };
std::string class_name(FailureClass c);
// A failed record is retried by --resume unless it is deterministic.
bool retryable(FailureClass c);

struct TaskRecord {
  std::string task_key;       // hex
  std::uint64_t task_id = 0;  // row in the run that produced it (informative: rows are matched by key)
  TaskStatus status = TaskStatus::pending;
  std::string error;
  FailureClass failure = FailureClass::none;  // of a failed record; none otherwise
  int attempts = 0;                           // within the run that produced the record (retries)
  int run = 0;
  int worker = 0;
  std::string host;
  double time_simulate = 0, time_analyse = 0;
  // The task's bulk-array file relative to the results file's folder (campaign/bulk_store.hpp),
  // empty when none was requested; the arrays themselves never enter the record.
  std::string bulk_file;
  pipeline::TaskResult result;
};

nlohmann::json to_json(const TaskRecord& r);
TaskRecord record_from_json(const nlohmann::json& j);

}  // namespace ttlsim::campaign
