#include "campaign/campaign_spec.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "campaign/canonical.hpp"
#include "core/error.hpp"

namespace ttlsim::campaign {

namespace {

using pipeline::KeySpec;
using pipeline::Kind;
using pipeline::Value;

SourcePos pos_of(const toml::node& n) {
  return {static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
}

class Parser {
 public:
  Parser(CampaignSpec& spec) : spec_(spec) {}

  [[noreturn]] void fail(SourcePos where, const std::string& key, const std::string& msg) const {
    std::string s = spec_.path;
    if (where.line > 0) s += ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
    throw InputError(s + ": key '" + key + "': " + msg);
  }

  void parse(const toml::table& root) {
    static const std::set<std::string> top = {"campaign", "storage", "base", "grid", "scenarios"};
    for (auto&& [k, v] : root)
      if (!top.contains(std::string(k.str())))
        fail(pos_of(v), std::string(k.str()),
             "unknown top-level key (allowed: campaign, storage, base, grid, scenarios)");
    const toml::table* campaign = root["campaign"].as_table();
    if (!campaign) fail({}, "campaign", "missing table [campaign] (name, seed, seeds are required)");
    parse_campaign(*campaign);
    keys_ = &spec_.task_pipeline().keys();
    if (const toml::node* s = root.get("storage")) parse_storage(table_of(*s, "storage"));
    if (const toml::node* b = root.get("base")) flatten(table_of(*b, "base"), "", "base", spec_.base);
    if (const toml::node* g = root.get("grid")) parse_grid(*g);
    if (const toml::node* s = root.get("scenarios")) parse_scenarios(*s);
  }

 private:
  const toml::table& table_of(const toml::node& n, const std::string& key) const {
    if (!n.is_table()) fail(pos_of(n), key, "must be a table");
    return *n.as_table();
  }

  double get_number(const toml::node& n, const std::string& key) const {
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    if (n.is_floating_point()) {
      const double x = n.as_floating_point()->get();
      if (!std::isfinite(x)) fail(pos_of(n), key, "must be a finite number");
      return x;
    }
    fail(pos_of(n), key, "must be a number");
  }

  std::uint64_t get_count(const toml::node& n, const std::string& key, std::int64_t min,
                          std::int64_t max) const {
    if (!n.is_integer()) fail(pos_of(n), key, "must be an integer");
    const std::int64_t v = n.as_integer()->get();
    if (v < min || v > max)
      fail(pos_of(n), key,
           "= " + std::to_string(v) + " is out of range [" + std::to_string(min) + ", " +
               std::to_string(max) + "]");
    return static_cast<std::uint64_t>(v);
  }

  std::string get_string(const toml::node& n, const std::string& key) const {
    if (!n.is_string()) fail(pos_of(n), key, "must be a string");
    return n.as_string()->get();
  }

  void parse_campaign(const toml::table& t) {
    static const std::set<std::string> allowed = {
        "name", "seed", "seeds", "pipeline", "retries", "time_budget", "progress_interval"};
    for (auto&& [k, v] : t) {
      const std::string key = "campaign." + std::string(k.str());
      const std::string name(k.str());
      if (!allowed.contains(name))
        fail(pos_of(v), key,
             "unknown key (allowed: name, seed, seeds, pipeline, retries, time_budget, progress_interval)");
      if (name == "name") spec_.name = get_string(v, key);
      if (name == "seed") spec_.seed = get_count(v, key, 0, std::numeric_limits<std::int64_t>::max());
      if (name == "seeds") spec_.n_seeds = get_count(v, key, 1, 100'000'000);
      if (name == "pipeline") {
        spec_.pipeline = get_string(v, key);
        try {
          find_pipeline(spec_.pipeline);
        } catch (const InputError& e) {
          fail(pos_of(v), key, e.what());
        }
      }
      if (name == "retries") spec_.retries = static_cast<int>(get_count(v, key, 0, 100));
      if (name == "time_budget") {
        spec_.time_budget = get_number(v, key);
        if (spec_.time_budget < 0) fail(pos_of(v), key, "must be ≥ 0 s (0 = unlimited)");
      }
      if (name == "progress_interval") {
        spec_.progress_interval = get_number(v, key);
        if (!(spec_.progress_interval > 0)) fail(pos_of(v), key, "must be > 0 s");
      }
    }
    if (spec_.name.empty()) fail(pos_of(t), "campaign.name", "is required and must not be empty");
    if (!t.contains("seed")) fail(pos_of(t), "campaign.seed", "is required (an integer ≥ 0)");
    if (!t.contains("seeds")) fail(pos_of(t), "campaign.seeds", "is required (an integer ≥ 1)");
  }

  void parse_storage(const toml::table& t) {
    for (auto&& [k, v] : t) {
      const std::string name(k.str()), key = "storage." + name;
      if (name == "spectra_seeds" || name == "timeseries_seeds") {
        const auto n = get_count(v, key, 0, 100'000'000);
        if (n > 0)
          fail(
              pos_of(v), key,
              "bulk storage (spectra, time series) is not implemented yet: no pipeline produces them; use 0");
        (name == "spectra_seeds" ? spec_.spectra_seeds : spec_.timeseries_seeds) = n;
      } else {
        fail(pos_of(v), key, "unknown key (allowed: spectra_seeds, timeseries_seeds)");
      }
    }
  }

  const KeySpec* find_key(const std::string& path) const {
    for (const auto& k : *keys_)
      if (k.path == path) return &k;
    return nullptr;
  }

  bool is_key_prefix(const std::string& prefix) const {
    for (const auto& k : *keys_)
      if (k.path.starts_with(prefix + ".")) return true;
    return false;
  }

  std::string allowed_keys() const {
    std::string s;
    for (const auto& k : *keys_) s += (s.empty() ? "" : ", ") + k.path;
    return s;
  }

  void check_range(const KeySpec& ks, double x, SourcePos where, const std::string& key) const {
    const bool low = ks.min_exclusive ? !(x > ks.min) : !(x >= ks.min);
    if (low || !(x <= ks.max)) {
      const std::string units = ks.units.empty() || ks.units == "1" ? "" : " " + ks.units;
      fail(where, key,
           "= " + format_number(x) + " is out of range " + (ks.min_exclusive ? "(" : "[") +
               format_number(ks.min) + ", " + format_number(ks.max) + "]" + units);
    }
  }

  void check_choice(const KeySpec& ks, const std::string& s, SourcePos where, const std::string& key) const {
    if (ks.choices.empty()) return;
    for (const auto& c : ks.choices)
      if (c == s) return;
    std::string allowed;
    for (const auto& c : ks.choices) allowed += (allowed.empty() ? "" : ", ") + c;
    fail(where, key, "\"" + s + "\" is not allowed (allowed: " + allowed + ")");
  }

  // Convert a TOML node into the value of scenario key ks.
  Value convert(const KeySpec& ks, const toml::node& n, const std::string& key) const {
    switch (ks.kind) {
      case Kind::boolean:
        if (!n.is_boolean()) fail(pos_of(n), key, "must be true or false");
        return n.as_boolean()->get();
      case Kind::number: {
        const double x = get_number(n, key);
        check_range(ks, x, pos_of(n), key);
        return x;
      }
      case Kind::string: {
        std::string s = get_string(n, key);
        check_choice(ks, s, pos_of(n), key);
        return s;
      }
      case Kind::number_list:
      case Kind::string_list: {
        const toml::array* a = n.as_array();
        if (!a) fail(pos_of(n), key, "must be an array");
        if (a->empty()) fail(pos_of(n), key, "must not be empty");
        if (ks.kind == Kind::number_list) {
          std::vector<double> xs;
          for (const auto& e : *a) {
            xs.push_back(get_number(e, key));
            check_range(ks, xs.back(), pos_of(e), key);
          }
          return xs;
        }
        std::vector<std::string> xs;
        for (const auto& e : *a) {
          xs.push_back(get_string(e, key));
          check_choice(ks, xs.back(), pos_of(e), key);
        }
        return xs;
      }
    }
    fail(pos_of(n), key, "unsupported kind");
  }

  // Scenario tables may use dotted keys or nested tables; both end up as dotted paths.
  void flatten(const toml::table& t, const std::string& prefix, const std::string& where_prefix,
               pipeline::Scenario& out) {
    for (auto&& [k, v] : t) {
      const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      const std::string key = where_prefix + "." + path;
      if (const KeySpec* ks = find_key(path)) {
        out[path] = convert(*ks, v, key);
      } else if (v.is_table() && is_key_prefix(path)) {
        flatten(*v.as_table(), path, where_prefix, out);
      } else {
        fail(pos_of(v), key,
             "unknown scenario key for pipeline '" + spec_.pipeline + "' (allowed: " + allowed_keys() + ")");
      }
    }
  }

  std::vector<Value> spaced(const toml::node& n, const std::string& key, bool log) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(pos_of(n), key, "must be [start, stop, count]");
    const double start = get_number(*a->get(0), key), stop = get_number(*a->get(1), key);
    const auto count = get_count(*a->get(2), key, 1, 1'000'000);
    std::vector<Value> out;
    for (std::uint64_t i = 0; i < count; ++i) {
      // numpy.linspace: start + i·(stop − start)/(count − 1), the last point exactly stop.
      double x = count == 1 ? start
                 : i + 1 == count
                     ? stop
                     : start + static_cast<double>(i) * ((stop - start) / static_cast<double>(count - 1));
      if (log) x = std::pow(10.0, x);
      out.emplace_back(x);
    }
    return out;
  }

  void parse_grid(const toml::node& g) {
    const toml::array* axes = g.as_array();
    if (!axes || !axes->is_array_of_tables())
      fail(pos_of(g), "grid", "must be an array of tables ([[grid]])");
    std::set<std::string> seen;
    for (const auto& entry : *axes) {
      const toml::table& t = *entry.as_table();
      GridAxis axis;
      axis.where = pos_of(entry);
      const toml::node* key = t.get("key");
      if (!key) fail(axis.where, "grid", "each [[grid]] needs key = \"<scenario key>\"");
      axis.key = get_string(*key, "grid.key");
      const KeySpec* ks = find_key(axis.key);
      if (!ks)
        fail(pos_of(*key), "grid.key",
             "\"" + axis.key + "\" is not a scenario key (allowed: " + allowed_keys() + ")");
      if (!seen.insert(axis.key).second)
        fail(pos_of(*key), "grid.key", "\"" + axis.key + "\" is swept twice");
      int forms = 0;
      for (auto&& [k, v] : t) {
        const std::string name(k.str()), where = "grid[" + axis.key + "]." + name;
        if (name == "key") continue;
        ++forms;
        if (name == "values") {
          const toml::array* a = v.as_array();
          if (!a) fail(pos_of(v), where, "must be an array of values");
          for (const auto& e : *a) axis.values.push_back(convert(*ks, e, where));
        } else if (name == "linspace" || name == "logspace") {
          if (ks->kind != Kind::number) fail(pos_of(v), where, "linspace/logspace need a numeric key");
          axis.values = spaced(v, where, name == "logspace");
          for (const auto& x : axis.values) check_range(*ks, std::get<double>(x), pos_of(v), where);
        } else {
          fail(pos_of(v), where, "unknown key (allowed: key, values, linspace, logspace)");
        }
      }
      if (forms != 1)
        fail(axis.where, "grid[" + axis.key + "]", "needs exactly one of values, linspace, logspace");
      if (axis.values.empty()) fail(axis.where, "grid[" + axis.key + "]", "empty grid axis (no values)");
      spec_.grid.push_back(std::move(axis));
    }
  }

  void parse_scenarios(const toml::node& s) {
    const toml::array* list = s.as_array();
    if (!list || !list->is_array_of_tables())
      fail(pos_of(s), "scenarios", "must be an array of tables ([[scenarios]])");
    if (list->empty()) fail(pos_of(s), "scenarios", "empty scenario list");
    for (std::size_t i = 0; i < list->size(); ++i) {
      pipeline::Scenario sc;
      const std::string where = "scenarios[" + std::to_string(i) + "]";
      flatten(*list->get(i)->as_table(), "", where, sc);
      for (const auto& axis : spec_.grid)
        if (sc.contains(axis.key))
          fail(pos_of(*list->get(i)), where + "." + axis.key,
               "is also a grid axis (set it in one place only)");
      spec_.scenarios.push_back(std::move(sc));
    }
  }

  CampaignSpec& spec_;
  const std::vector<KeySpec>* keys_ = nullptr;
};

}  // namespace

CampaignSpec parse_campaign_spec(const std::string& text, const std::string& path) {
  CampaignSpec spec;
  spec.path = path;
  spec.text = text;
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) +
                     ": malformed TOML: " + std::string(e.description()));
  }
  Parser(spec).parse(root);
  return spec;
}

CampaignSpec read_campaign_spec(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the campaign spec (missing or unreadable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_campaign_spec(ss.str(), path);
}

std::string fixed_settings_text(const CampaignSpec& spec) {
  return "pipeline=" + spec.pipeline + "\nseed=" + std::to_string(spec.seed) +
         "\nspectra_seeds=" + std::to_string(spec.spectra_seeds) +
         "\ntimeseries_seeds=" + std::to_string(spec.timeseries_seeds) + "\n";
}

}  // namespace ttlsim::campaign
