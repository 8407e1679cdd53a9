#include "config.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "io/json_reader.hpp"

namespace radreg {

namespace {

std::string number_text(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

/// No control characters: strings from the config reach the log and the status topic.
bool printable(const std::string& s) {
  for (unsigned char c : s)
    if (c < 0x20 || c == 0x7f) return false;
  return true;
}

// ---- the parser ----------------------------------------------------------------------------

class ReadVisitor {
 public:
  ReadVisitor(JsonObject& root, std::vector<std::string>& warnings, std::string file)
      : warnings_(warnings), file_(std::move(file)) {
    stack_.push_back(&root);
  }

  void number(const KeyInfo& k, double& x, double lo, double hi) {
    if (present(k)) x = top().number(k.name, lo, hi);
  }
  template <class T>
  void integer(const KeyInfo& k, T& x, long long lo, long long hi) {
    if (present(k)) x = static_cast<T>(top().integer(k.name, lo, hi));
  }
  void boolean(const KeyInfo& k, bool& x) {
    if (present(k)) x = top().boolean_or(k.name, x);
  }
  void text(const KeyInfo& k, std::string& s, std::size_t max_len) {
    if (!present(k)) return;
    s = top().string(k.name);
    if (s.size() > max_len) top().fail(k.name, "longer than " + std::to_string(max_len) + " characters");
    if (!printable(s)) top().fail(k.name, "must not contain control characters");
  }
  void path(const KeyInfo& k, std::string& s) { text(k, s, 4096); }
  template <class E, std::size_t N>
  void choice(const KeyInfo& k, E& e, const EnumName<E> (&table)[N]) {
    if (!present(k)) return;
    const std::string s = top().string(k.name);
    if (!parse_enum(table, s, e)) top().fail(k.name, "must be one of " + enum_choices(table));
  }
  template <class F>
  void object(std::string_view name, bool required, F&& fn) {
    if (!top().has(name)) {
      if (required) top().fail(name, "required key is missing");
      return;
    }
    JsonObject o = top().object(name);
    stack_.push_back(&o);
    fn();
    stack_.pop_back();
    o.finish();
  }
  template <class T, class F>
  void array(std::string_view name, std::size_t min, std::size_t max, std::vector<T>& out, F&& fn) {
    out.clear();
    top().each(name, [&](JsonObject& o) {
      T t;
      stack_.push_back(&o);
      fn(t);
      stack_.pop_back();
      out.push_back(t);
    });
    if (out.size() < min) top().fail(name, "at least " + std::to_string(min) + " entr" + (min == 1 ? "y is" : "ies are") + " required");
    if (out.size() > max) top().fail(name, "at most " + std::to_string(max) + " entries");
  }
  void deprecated(std::string_view old_name, std::string_view new_key, double& x, double lo, double hi) {
    if (!top().has(old_name)) return;
    x = top().number(old_name, lo, hi);
    warnings_.push_back(file_ + ": key '" + top().key_path(old_name) + "' is deprecated, use '" + std::string(new_key) +
                        "' (applied to it)");
  }

 private:
  JsonObject& top() { return *stack_.back(); }
  bool present(const KeyInfo& k) {
    if (top().has(k.name)) return true;
    if (k.required) top().fail(k.name, "required key is missing");
    return false;
  }
  std::vector<JsonObject*> stack_;
  std::vector<std::string>& warnings_;
  std::string file_;
};

// ---- flattening (for the reload diff) and documentation ------------------------------------

/// Walks the keys with their full paths; `Sink` gets (path, info-ish, value text).
class PathVisitor {
 public:
  std::string at(std::string_view name) const { return prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name); }

 protected:
  template <class F>
  void nested(const std::string& p, F&& fn) {
    const std::string saved = prefix_;
    prefix_ = p;
    fn();
    prefix_ = saved;
  }
  std::string prefix_;
};

class FlattenVisitor : public PathVisitor {
 public:
  std::map<std::string, std::pair<std::string, Apply>> values;

  void number(const KeyInfo& k, double& x, double, double) { put(k, number_text(x)); }
  template <class T>
  void integer(const KeyInfo& k, T& x, long long, long long) { put(k, std::to_string(x)); }
  void boolean(const KeyInfo& k, bool& x) { put(k, x ? "true" : "false"); }
  void text(const KeyInfo& k, std::string& s, std::size_t) { put(k, s); }
  void path(const KeyInfo& k, std::string& s) { put(k, s); }
  template <class E, std::size_t N>
  void choice(const KeyInfo& k, E& e, const EnumName<E> (&table)[N]) { put(k, enum_name(table, e)); }
  template <class F>
  void object(std::string_view name, bool, F&& fn) { nested(at(name), fn); }
  template <class T, class F>
  void array(std::string_view name, std::size_t, std::size_t, std::vector<T>& v, F&& fn) {
    values[at(name)] = {std::to_string(v.size()) + " entries", Apply::kRestart};
    for (std::size_t i = 0; i < v.size(); ++i) nested(at(name) + "[" + std::to_string(i) + "]", [&] { fn(v[i]); });
  }
  void deprecated(std::string_view, std::string_view, double&, double, double) {}

 private:
  void put(const KeyInfo& k, std::string v) { values[at(k.name)] = {std::move(v), k.apply}; }
};

class DocVisitor : public PathVisitor {
 public:
  std::vector<KeyDoc> rows;

  void number(const KeyInfo& k, double& x, double lo, double hi) {
    add(k, "number", number_text(x), "[" + number_text(lo) + ", " + number_text(hi) + "]");
  }
  template <class T>
  void integer(const KeyInfo& k, T& x, long long lo, long long hi) {
    add(k, "integer", std::to_string(x), "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  void boolean(const KeyInfo& k, bool& x) { add(k, "boolean", x ? "true" : "false", ""); }
  void text(const KeyInfo& k, std::string& s, std::size_t max) {
    add(k, "string", s.empty() ? "\"\"" : "\"" + s + "\"", "at most " + std::to_string(max) + " characters");
  }
  void path(const KeyInfo& k, std::string& s) { add(k, "path", s.empty() ? "\"\"" : "\"" + s + "\"", ""); }
  template <class E, std::size_t N>
  void choice(const KeyInfo& k, E& e, const EnumName<E> (&table)[N]) {
    add(k, "string", std::string("\"") + enum_name(table, e) + "\"", "one of " + enum_choices(table));
  }
  template <class F>
  void object(std::string_view name, bool, F&& fn) { nested(at(name), fn); }
  template <class T, class F>
  void array(std::string_view name, std::size_t, std::size_t, std::vector<T>&, F&& fn) {
    T t;
    nested(at(name) + "[]", [&] { fn(t); });
  }
  void deprecated(std::string_view old_name, std::string_view new_key, double& x, double lo, double hi) {
    KeyDoc d;
    d.key = at(old_name);
    d.type = "number";
    d.default_value = number_text(x);
    d.range = "[" + number_text(lo) + ", " + number_text(hi) + "]";
    d.doc = "deprecated: use " + std::string(new_key);
    rows.push_back(d);
  }

 private:
  void add(const KeyInfo& k, std::string type, std::string def, std::string range) {
    KeyDoc d;
    d.key = at(k.name);
    d.type = std::move(type);
    d.default_value = k.required ? "(required)" : std::move(def);
    d.range = std::move(range);
    d.unit = std::string(k.unit);
    d.apply = k.apply;
    d.required = k.required;
    d.doc = std::string(k.doc);
    rows.push_back(std::move(d));
  }
};

}  // namespace

DaemonConfig load_config(const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  JsonObject root(doc, path, "");
  DaemonConfig c;
  c.source_file = path;
  ReadVisitor v(root, c.warnings, path);
  describe_config(v, c);
  root.finish();
  RestartSettings& rs = c.restart;
  if (rs.instance.empty()) root.fail("instance", "must be 1..64 characters");
  std::set<SensorId> ids;
  for (std::size_t i = 0; i < rs.radars.size(); ++i) {
    RadarConfig& r = rs.radars[i];
    if (!ids.insert(r.id).second)
      throw ConfigError(path + ": key 'radars[" + std::to_string(i) + "].id': duplicate radar id " + std::to_string(r.id));
    if (r.name.empty()) r.name = "radar-" + std::to_string(r.id);
  }
  // relative paths are relative to the config file's folder
  const auto base = std::filesystem::path(path).parent_path();
  auto resolve = [&](std::string& p) {
    if (!p.empty() && std::filesystem::path(p).is_relative()) p = (base / p).lexically_normal().string();
  };
  resolve(rs.dds.profiles_file);
  resolve(rs.state_dir);
  // settings that are valid one by one but not together
  if (rs.bias.min_pairs > rs.bias.max_window_plots)
    throw ConfigError(path + ": key 'bias.min_pairs': " + std::to_string(rs.bias.min_pairs) +
                      " exceeds bias.max_window_plots (" + std::to_string(rs.bias.max_window_plots) +
                      "): no estimate could ever be made");
  if (rs.dds.profiles_file.empty())
    c.warnings.push_back(path + ": no dds.profiles_file: Fast DDS's built-in transports are used (UDP on every "
                                "interface and shared memory); name a profiles file to choose them");
  return c;
}

std::vector<KeyDoc> config_keys() {
  DaemonConfig c;
  DocVisitor v;
  describe_config(v, c);
  return v.rows;
}

std::vector<std::pair<std::string, Apply>> changed_keys(const DaemonConfig& a, const DaemonConfig& b) {
  DaemonConfig ca = a, cb = b;
  FlattenVisitor fa, fb;
  describe_config(fa, ca);
  describe_config(fb, cb);
  std::vector<std::pair<std::string, Apply>> out;
  std::set<std::string> keys;
  for (const auto& [k, v] : fa.values) keys.insert(k);
  for (const auto& [k, v] : fb.values) keys.insert(k);
  for (const auto& k : keys) {
    const auto ia = fa.values.find(k), ib = fb.values.find(k);
    if (ia == fa.values.end() || ib == fb.values.end()) {
      out.emplace_back(k, Apply::kRestart);  // an array entry that exists in one only
    } else if (ia->second.first != ib->second.first) {
      out.emplace_back(k, ia->second.second);
    }
  }
  return out;
}

}  // namespace radreg
