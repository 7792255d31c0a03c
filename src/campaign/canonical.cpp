#include "campaign/canonical.hpp"

#include <charconv>
#include <cstdio>
#include <system_error>

#include "core/toml_canonical.hpp"

namespace ttlsim::campaign {

std::string format_number(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
  return std::string(buf, r.ptr);
}

std::string format_value(const pipeline::Value& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(double x) const { return format_number(x); }
    std::string operator()(const std::string& s) const { return json_quoted(s); }
    std::string operator()(const std::vector<double>& xs) const {
      std::string out = "[";
      for (std::size_t i = 0; i < xs.size(); ++i) {
        if (i) out += ',';
        out += format_number(xs[i]);
      }
      return out + "]";
    }
    std::string operator()(const std::vector<std::string>& xs) const {
      std::string out = "[";
      for (std::size_t i = 0; i < xs.size(); ++i) {
        if (i) out += ',';
        out += json_quoted(xs[i]);
      }
      return out + "]";
    }
  };
  return std::visit(Visitor{}, v);
}

std::string canonical_text(const pipeline::Scenario& s) {
  std::string out;
  for (const auto& [path, value] : s) out += path + "=" + format_value(value) + "\n";
  return out;
}

}  // namespace ttlsim::campaign
