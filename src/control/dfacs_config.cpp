#include "control/dfacs_config.hpp"

#include <toml++/toml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "core/error.hpp"

namespace ttlsim::control {

const char* loop_name(LoopId id) {
  static constexpr std::array<const char*, 4> names = {"attitude", "mosa", "drag_free", "suspension"};
  return names[static_cast<std::size_t>(id)];
}

Eigen::Index loop_raw_size(LoopId id) {
  return (id == LoopId::attitude || id == LoopId::mosa) ? n_raw_angular : n_raw_translational;
}

Eigen::Index loop_output_size(LoopId id) {
  static constexpr std::array<Eigen::Index, 4> n = {3, 2, 3, 4};
  return n[static_cast<std::size_t>(id)];
}

namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_ + ": [" + key + "] " + what);
  }

  const toml::table& table(const toml::table& parent, const std::string& prefix,
                           const std::string& key) const {
    const toml::node* n = parent.get(key);
    const std::string full = prefix.empty() ? key : prefix + "." + key;
    if (!n) fail(full, "missing table");
    if (!n->is_table()) fail(full, "must be a table");
    return *n->as_table();
  }

  void only_keys(const toml::table& t, const std::string& prefix,
                 const std::set<std::string>& allowed) const {
    for (const auto& [k, v] : t) {
      const std::string key(k.str());
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(prefix + "." + key, "unknown key (allowed: " + list + ")");
      }
    }
  }

  double number(const toml::table& t, const std::string& prefix, const std::string& key) const {
    const toml::node* n = t.get(key);
    if (!n) fail(prefix + "." + key, "missing number");
    if (auto v = n->value<double>()) return *v;
    fail(prefix + "." + key, "must be a number");
  }

  // A matrix as an array of equal-length rows of numbers; [] is a matrix with zero rows.
  Eigen::MatrixXd matrix(const toml::table& t, const std::string& prefix, const std::string& key,
                         Eigen::Index rows, Eigen::Index cols) const {
    const std::string full = prefix + "." + key;
    const toml::node* n = t.get(key);
    if (!n) fail(full, "missing matrix (expected " + shape(rows, cols) + ")");
    const toml::array* a = n->as_array();
    if (!a) fail(full, "must be an array of rows");
    const Eigen::Index r = static_cast<Eigen::Index>(a->size());
    Eigen::Index c = -1;
    Eigen::MatrixXd M;
    for (Eigen::Index i = 0; i < r; ++i) {
      const toml::array* row = (*a)[static_cast<std::size_t>(i)].as_array();
      if (!row) fail(full, "row " + std::to_string(i) + " is not an array");
      if (c < 0) {
        c = static_cast<Eigen::Index>(row->size());
        M.resize(r, c);
      }
      if (static_cast<Eigen::Index>(row->size()) != c) fail(full, "rows of unequal length");
      for (Eigen::Index j = 0; j < c; ++j) {
        auto v = (*row)[static_cast<std::size_t>(j)].value<double>();
        if (!v) fail(full, "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is not a number");
        M(i, j) = *v;
      }
    }
    if (r == 0) {
      c = cols < 0 ? 0 : cols;
      M.resize(0, c);
    }
    if ((rows >= 0 && r != rows) || (cols >= 0 && r > 0 && c != cols))
      fail(full, "has shape " + shape(r, c) + ", expected " + shape(rows, cols));
    return M;
  }

  static std::string shape(Eigen::Index r, Eigen::Index c) {
    auto s = [](Eigen::Index v) { return v < 0 ? std::string("any") : std::to_string(v); };
    return s(r) + "x" + s(c);
  }

  // (A, B, C, D) with B: n×inputs, C: outputs×n (outputs < 0: taken from C/D).
  StateSpace block(const toml::table& t, const std::string& prefix, Eigen::Index inputs,
                   Eigen::Index outputs) const {
    only_keys(t, prefix, {"A", "B", "C", "D"});
    const Eigen::MatrixXd A = matrix(t, prefix, "A", -1, -1);
    const Eigen::Index n = A.rows();
    if (A.cols() != n) fail(prefix + ".A", "has shape " + shape(A.rows(), A.cols()) + ", must be square");
    const Eigen::MatrixXd D = matrix(t, prefix, "D", outputs, inputs);
    const Eigen::MatrixXd B = matrix(t, prefix, "B", n, inputs);
    const Eigen::MatrixXd C = n == 0 ? Eigen::MatrixXd(D.rows(), 0) : matrix(t, prefix, "C", D.rows(), n);
    return StateSpace(A, B, C, D);
  }

 private:
  std::string source_;
};

LoopConfig parse_loop(const Reader& rd, const toml::table& dfacs, const toml::table* actuation_noise,
                      LoopId id) {
  const std::string prefix = std::string("dfacs.") + loop_name(id);
  const toml::table& t = rd.table(dfacs, "dfacs", loop_name(id));
  rd.only_keys(t, prefix,
               {"input_matrix", "output_matrix", "noise_keys", "noise_matrix", "controller", "actuation"});
  LoopConfig cfg;
  cfg.id = id;
  cfg.input_matrix = rd.matrix(t, prefix, "input_matrix", -1, loop_raw_size(id));
  if (cfg.input_matrix.rows() == 0) rd.fail(prefix + ".input_matrix", "needs at least one row (axis)");
  cfg.output_matrix = rd.matrix(t, prefix, "output_matrix", loop_output_size(id), -1);
  cfg.controller = rd.block(rd.table(t, prefix, "controller"), prefix + ".controller", cfg.n_axes(), -1);
  cfg.actuation = rd.block(rd.table(t, prefix, "actuation"), prefix + ".actuation",
                           cfg.controller.n_outputs(), cfg.output_matrix.cols());

  const toml::node* keys = t.get("noise_keys");
  if (!keys || !keys->is_array()) rd.fail(prefix + ".noise_keys", "missing array of [noise.actuation] keys");
  for (const toml::node& k : *keys->as_array()) {
    auto s = k.value<std::string>();
    if (!s) rd.fail(prefix + ".noise_keys", "entries must be strings");
    if (!actuation_noise) rd.fail("noise.actuation", "missing table (named by " + prefix + ".noise_keys)");
    const toml::node* v = actuation_noise->get(*s);
    if (!v || !v->value<double>())
      rd.fail(prefix + ".noise_keys", "names '" + *s + "', which is not a number in [noise.actuation]");
    if (*v->value<double>() < 0.0) rd.fail("noise.actuation." + *s, "must be >= 0");
    cfg.noise_keys.push_back(*s);
    cfg.noise_asd.push_back(*v->value<double>());
  }
  cfg.noise_matrix = rd.matrix(t, prefix, "noise_matrix", loop_output_size(id),
                               static_cast<Eigen::Index>(cfg.noise_keys.size()));
  return cfg;
}

}  // namespace

DfacsConfig parse_dfacs(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ": TOML syntax error at line " << e.source().begin.line << ": " << e.description();
    throw InputError(os.str());
  }
  Reader rd(source);
  const toml::table& dfacs = rd.table(root, "", "dfacs");
  rd.only_keys(dfacs, "dfacs", {"fs", "attitude", "mosa", "drag_free", "suspension"});
  DfacsConfig cfg;
  cfg.fs = rd.number(dfacs, "dfacs", "fs");
  if (!(cfg.fs > 0.0)) rd.fail("dfacs.fs", "must be > 0 Hz");
  const toml::table* noise = nullptr;
  if (const toml::node* n = root.get("noise"); n && n->is_table())
    if (const toml::node* a = n->as_table()->get("actuation"); a && a->is_table()) noise = a->as_table();
  for (LoopId id : all_loops) cfg.loops[static_cast<std::size_t>(id)] = parse_loop(rd, dfacs, noise, id);
  return cfg;
}

DfacsConfig load_dfacs(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the parameter file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_dfacs(ss.str(), file.string());
}

}  // namespace ttlsim::control
