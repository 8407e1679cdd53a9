#include "json_tolerance.hpp"

#include <cmath>
#include <set>

namespace radreg::test {
namespace {

struct Walker {
  const std::vector<FieldRule>& rules;
  std::size_t max_lines;
  std::vector<std::string> out;
  std::size_t more = 0;

  const FieldRule* rule_for(const std::string& path) const {
    const FieldRule* best = nullptr;
    for (const auto& r : rules)
      if (path.size() >= r.suffix.size() && path.compare(path.size() - r.suffix.size(), r.suffix.size(), r.suffix) == 0 &&
          (!best || r.suffix.size() > best->suffix.size()))
        best = &r;
    return best;
  }

  void diff(const std::string& path, const std::string& what) {
    if (out.size() < max_lines) out.push_back((path.empty() ? "(root)" : path) + ": " + what);
    else ++more;
  }

  static std::string show(const nlohmann::json& j) {
    std::string s = j.dump();
    return s.size() > 80 ? s.substr(0, 77) + "..." : s;
  }

  void walk(const nlohmann::json& g, const nlohmann::json& a, const std::string& path) {
    static const FieldRule kDefault{};
    const FieldRule* r = rule_for(path);
    if (r && r->ignore) return;
    if (g.is_number() && a.is_number()) {
      const FieldRule& rr = r ? *r : kDefault;
      const double x = g.get<double>(), y = a.get<double>();
      const bool same = (std::isnan(x) && std::isnan(y)) || x == y || std::abs(x - y) <= rr.abs + rr.rel * std::abs(x);
      if (!same) diff(path, "golden " + show(g) + ", actual " + show(a));
      return;
    }
    if (g.type() != a.type()) return diff(path, "golden " + show(g) + ", actual " + show(a) + " (type differs)");
    if (g.is_object()) {
      std::set<std::string> keys;
      for (auto it = g.begin(); it != g.end(); ++it) keys.insert(it.key());
      for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
      for (const auto& k : keys) {
        const std::string p = path.empty() ? k : path + "." + k;
        const bool in_g = g.contains(k), in_a = a.contains(k);
        if (in_g && in_a) walk(g.at(k), a.at(k), p);
        else if (!(rule_for(p) && rule_for(p)->ignore)) diff(p, in_g ? "missing in the actual output" : "new in the actual output");
      }
      return;
    }
    if (g.is_array()) {
      if (g.size() != a.size())
        return diff(path, "golden has " + std::to_string(g.size()) + " elements, actual " + std::to_string(a.size()));
      for (std::size_t i = 0; i < g.size(); ++i) walk(g[i], a[i], path + "[" + std::to_string(i) + "]");
      return;
    }
    if (g != a) diff(path, "golden " + show(g) + ", actual " + show(a));
  }
};

}  // namespace

std::vector<std::string> json_differences(const nlohmann::json& golden, const nlohmann::json& actual,
                                          const std::vector<FieldRule>& rules, std::size_t max_lines) {
  Walker w{rules, max_lines, {}, 0};
  w.walk(golden, actual, "");
  if (w.more) w.out.push_back("... and " + std::to_string(w.more) + " more differences");
  return w.out;
}

}  // namespace radreg::test
