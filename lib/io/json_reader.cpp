#include "io/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace radreg {

namespace {

/// The key path of the value being parsed, and the keys already seen in each open object (for
/// duplicate keys: nlohmann keeps the last one silently, radreg rejects them).
struct ParseTracker {
  struct Level {
    bool object = false;
    std::set<std::string> keys;
    std::string name;  // this level's key (or [index]) in its parent
    std::size_t index = 0;
  };
  std::vector<Level> stack;
  std::string pending_key;
  std::string duplicate;

  std::string path() const {
    std::string p;
    for (std::size_t i = 1; i < stack.size(); ++i) {
      const std::string& n = stack[i].name;
      if (!p.empty() && n.front() != '[') p += '.';
      p += n;
    }
    if (!pending_key.empty() && !stack.empty() && stack.back().object) p += (p.empty() ? "" : ".") + pending_key;
    return p;
  }
  std::string child_name() {
    if (stack.empty()) return "";
    Level& top = stack.back();
    if (top.object) return pending_key;
    return "[" + std::to_string(top.index++) + "]";
  }
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& name) {
  ParseTracker t;
  auto cb = [&t](int depth, nlohmann::json::parse_event_t ev, nlohmann::json& parsed) {
    (void)depth;
    using E = nlohmann::json::parse_event_t;
    switch (ev) {
      case E::object_start:
      case E::array_start: {
        ParseTracker::Level l;
        l.object = ev == E::object_start;
        l.name = t.child_name();
        t.pending_key.clear();
        t.stack.push_back(std::move(l));
        break;
      }
      case E::key: {
        const std::string k = parsed.get<std::string>();
        if (!t.stack.back().keys.insert(k).second && t.duplicate.empty()) {
          t.pending_key = k;
          t.duplicate = t.path();
        }
        t.pending_key = k;
        break;
      }
      case E::object_end:
      case E::array_end:
        t.stack.pop_back();
        t.pending_key.clear();
        break;
      case E::value:
        if (!t.stack.empty() && !t.stack.back().object) ++t.stack.back().index;
        t.pending_key.clear();
        break;
    }
    return true;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text, cb, true, /*ignore_comments=*/false);
  } catch (const nlohmann::json::parse_error& e) {
    const std::string where = t.path();
    throw ConfigError(name + ": not valid JSON" + (where.empty() ? "" : " at key '" + where + "'") + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double (1e400)
    const std::string where = t.path();
    throw ConfigError(name + ": " + (where.empty() ? "" : "key '" + where + "': ") + "value not representable (" + e.what() + ")");
  }
  if (!t.duplicate.empty()) throw ConfigError(name + ": key '" + t.duplicate + "': duplicate key (each key may appear once)");
  return j;
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_json_text(ss.str(), path);
}

JsonObject::JsonObject(const nlohmann::json& j, std::string file, std::string path)
    : j_(j), file_(std::move(file)), path_(std::move(path)) {
  if (!j_.is_object()) throw ConfigError(file_ + ": " + (path_.empty() ? "document" : path_) + ": expected an object");
}

std::string JsonObject::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void JsonObject::fail(std::string_view key, const std::string& what) const {
  throw ConfigError(file_ + ": key '" + key_path(key) + "': " + what);
}

bool JsonObject::has(std::string_view key) const { return j_.contains(std::string(key)); }

const nlohmann::json& JsonObject::at(std::string_view key) {
  const std::string k(key);
  if (!j_.contains(k)) fail(key, "required key is missing");
  seen_.push_back(k);
  return j_.at(k);
}

double JsonObject::number(std::string_view key, double lo, double hi) {
  const auto& v = at(key);
  if (!v.is_number()) fail(key, "expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d) || d < lo || d > hi) {
    std::ostringstream os;
    os << "value " << d << " out of range [" << lo << ", " << hi << "]";
    fail(key, os.str());
  }
  return d;
}

double JsonObject::number_or(std::string_view key, double def, double lo, double hi) {
  return has(key) ? number(key, lo, hi) : def;
}

long long JsonObject::integer(std::string_view key, long long lo, long long hi) {
  const auto& v = at(key);
  if (!v.is_number_integer()) fail(key, "expected an integer");
  const long long d = v.get<long long>();
  if (d < lo || d > hi) fail(key, "value " + std::to_string(d) + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return d;
}

long long JsonObject::integer_or(std::string_view key, long long def, long long lo, long long hi) {
  return has(key) ? integer(key, lo, hi) : def;
}

bool JsonObject::boolean_or(std::string_view key, bool def) {
  if (!has(key)) return def;
  const auto& v = at(key);
  if (!v.is_boolean()) fail(key, "expected true or false");
  return v.get<bool>();
}

std::string JsonObject::string(std::string_view key) {
  const auto& v = at(key);
  if (!v.is_string()) fail(key, "expected a string");
  return v.get<std::string>();
}

std::string JsonObject::string_or(std::string_view key, std::string def) {
  return has(key) ? string(key) : def;
}

JsonObject JsonObject::object(std::string_view key) {
  const auto& v = at(key);
  if (!v.is_object()) fail(key, "expected an object");
  return JsonObject(v, file_, key_path(key));
}

void JsonObject::each(std::string_view key, const std::function<void(JsonObject&)>& fn, bool required) {
  if (!required && !has(key)) return;
  const auto& v = at(key);
  if (!v.is_array()) fail(key, "expected an array");
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    if (!v[i].is_object()) throw ConfigError(file_ + ": key '" + p + "': expected an object");
    JsonObject o(v[i], file_, p);
    fn(o);
    o.finish();
  }
}

void JsonObject::numbers(std::string_view key, double* out, std::size_t n, double lo, double hi) {
  const auto& v = at(key);
  if (!v.is_array() || v.size() != n) fail(key, "expected an array of " + std::to_string(n) + " numbers");
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].is_number()) fail(key, "element " + std::to_string(i) + " is not a number");
    out[i] = v[i].get<double>();
    if (!std::isfinite(out[i]) || out[i] < lo || out[i] > hi)
      fail(key, "element " + std::to_string(i) + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

void JsonObject::ignore_rest() {
  for (auto it = j_.begin(); it != j_.end(); ++it) seen_.push_back(it.key());
}

void JsonObject::finish() const {
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (std::find(seen_.begin(), seen_.end(), it.key()) == seen_.end())
      throw ConfigError(file_ + ": key '" + key_path(it.key()) + "': unknown key");
}

std::pair<RadarEntry, JsonObject> read_radar_entry(JsonObject& r, std::set<SensorId>& ids) {
  RadarEntry e;
  e.id = static_cast<SensorId>(r.integer("id", 0, 0xFFFFFFFFLL));
  if (!ids.insert(e.id).second) r.fail("id", "duplicate radar id " + std::to_string(e.id));
  e.name = r.string_or("name", "radar-" + std::to_string(e.id));
  JsonObject s = r.object("site");
  e.site.lat_deg = s.number("lat_deg", -90, 90);
  e.site.lon_deg = s.number("lon_deg", -180, 180);
  e.site.height_m = s.number("height_m", -500, 9000);
  return {e, s};
}

}  // namespace radreg
