#include "campaign/record.hpp"

#include <cmath>

#include "core/error.hpp"

namespace ttlsim::campaign {

namespace {

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

double get_num(const nlohmann::json& j) { return j.is_null() ? pipeline::not_available : j.get<double>(); }

template <std::size_t N>
nlohmann::json nums(const std::array<double, N>& xs) {
  auto a = nlohmann::json::array();
  for (double x : xs) a.push_back(num(x));
  return a;
}

template <std::size_t N>
void get_nums(const nlohmann::json& j, std::array<double, N>& xs) {
  if (!j.is_array() || j.size() != N)
    throw Error("journal record: array of " + std::to_string(N) + " expected");
  for (std::size_t i = 0; i < N; ++i) xs[i] = get_num(j[i]);
}

}  // namespace

std::string class_name(FailureClass c) {
  return c == FailureClass::deterministic ? "deterministic"
         : c == FailureClass::environment ? "environment"
                                          : "";
}

bool retryable(FailureClass c) { return c != FailureClass::deterministic; }

nlohmann::json to_json(const TaskRecord& r) {
  nlohmann::json j;
  j["type"] = "task";
  j["key"] = r.task_key;
  j["id"] = r.task_id;
  j["status"] = static_cast<std::int64_t>(r.status);
  j["error"] = r.error;
  if (r.failure != FailureClass::none) j["class"] = class_name(r.failure);
  j["attempts"] = r.attempts;
  j["run"] = r.run;
  j["worker"] = r.worker;
  j["host"] = r.host;
  j["t_sim"] = r.time_simulate;
  j["t_ana"] = r.time_analyse;
  if (!r.bulk_file.empty()) j["bulk"] = r.bulk_file;
  const auto& t = r.result;
  j["c_true"] = nums(t.c_true);
  j["bias_k"] = nums(t.bias_k);
  j["dws_corr"] = nums(t.dws_correlation);
  j["sigma_inst"] = num(t.sigma_inst);
  j["sub_rms"] = num(t.subtraction_rms);
  j["sub_max"] = num(t.subtraction_max);
  auto est = nlohmann::json::array();
  for (const auto& e : t.estimators) {
    est.push_back({{"name", e.name},
                   {"c_hat", nums(e.c_hat)},
                   {"sigma", nums(e.sigma)},
                   {"rms", num(e.rms)},
                   {"rms_eta", num(e.rms_eta)},
                   {"rms_phi", num(e.rms_phi)},
                   {"rms_rel", num(e.rms_rel)},
                   {"lambda", num(e.lambda)},
                   {"cond", num(e.condition_number)}});
  }
  j["estimators"] = est;
  auto timing = nlohmann::json::object();
  for (const auto& [stage, seconds] : t.timing) timing[stage] = seconds;
  j["timing"] = timing;
  return j;
}

TaskRecord record_from_json(const nlohmann::json& j) {
  TaskRecord r;
  r.task_key = j.at("key").get<std::string>();
  r.task_id = j.at("id").get<std::uint64_t>();
  r.status = static_cast<TaskStatus>(j.at("status").get<std::int64_t>());
  r.error = j.at("error").get<std::string>();
  // Records of builds before the failure classes have none: a failed one counts as environment.
  if (r.status == TaskStatus::failed) {
    const std::string c = j.value("class", "environment");
    r.failure = c == "deterministic" ? FailureClass::deterministic : FailureClass::environment;
  }
  r.attempts = j.at("attempts").get<int>();
  r.run = j.at("run").get<int>();
  r.worker = j.at("worker").get<int>();
  r.host = j.at("host").get<std::string>();
  r.time_simulate = j.at("t_sim").get<double>();
  r.time_analyse = j.at("t_ana").get<double>();
  r.bulk_file = j.value("bulk", "");
  auto& t = r.result;
  get_nums(j.at("c_true"), t.c_true);
  get_nums(j.at("bias_k"), t.bias_k);
  get_nums(j.at("dws_corr"), t.dws_correlation);
  t.sigma_inst = get_num(j.at("sigma_inst"));
  t.subtraction_rms = get_num(j.at("sub_rms"));
  t.subtraction_max = get_num(j.at("sub_max"));
  for (const auto& e : j.at("estimators")) {
    pipeline::EstimatorResult x;
    x.name = e.at("name").get<std::string>();
    get_nums(e.at("c_hat"), x.c_hat);
    get_nums(e.at("sigma"), x.sigma);
    x.rms = get_num(e.at("rms"));
    x.rms_eta = get_num(e.at("rms_eta"));
    x.rms_phi = get_num(e.at("rms_phi"));
    x.rms_rel = get_num(e.at("rms_rel"));
    x.lambda = get_num(e.at("lambda"));
    x.condition_number = get_num(e.at("cond"));
    t.estimators.push_back(std::move(x));
  }
  for (const auto& [stage, seconds] : j.at("timing").items())
    t.timing.emplace_back(stage, seconds.get<double>());
  return r;
}

}  // namespace ttlsim::campaign
