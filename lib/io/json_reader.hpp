// Strict reading of JSON documents into typed structs (used by the daemon's config and by the
// scenario loader): every key must be known, every value in range, and every error names the file
// and the key path ("radars[1].site.lat_deg").
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "types/samples.hpp"

namespace radreg {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads and parses a JSON file; throws ConfigError "FILE: ..." on I/O or syntax errors, on a
/// duplicate key and on a number a double cannot hold, naming the key path where it can.
nlohmann::json read_json_file(const std::string& path);
/// The same for text already read (`name` names it in messages).
nlohmann::json parse_json_text(const std::string& text, const std::string& name);

/// A cursor on one JSON object: reads keys, checks types and ranges, and at the end rejects any
/// key that was not read.
class JsonObject {
 public:
  JsonObject(const nlohmann::json& j, std::string file, std::string path);

  bool has(std::string_view key) const;
  double number(std::string_view key, double lo, double hi);
  double number_or(std::string_view key, double def, double lo, double hi);
  long long integer(std::string_view key, long long lo, long long hi);
  long long integer_or(std::string_view key, long long def, long long lo, long long hi);
  bool boolean_or(std::string_view key, bool def);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string def);
  JsonObject object(std::string_view key);
  /// Each element of an array of objects, in order.
  void each(std::string_view key, const std::function<void(JsonObject&)>& fn, bool required = true);
  /// A fixed-length array of numbers.
  void numbers(std::string_view key, double* out, std::size_t n, double lo, double hi);
  /// Throws for any key never asked for.
  void finish() const;
  /// Counts `key` as read (for a value the caller checked itself).
  void mark_read(std::string_view key) { seen_.emplace_back(key); }
  /// Counts every key as read (an entry the caller skips as a whole).
  void ignore_rest();

  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  std::string key_path(std::string_view key) const;

 private:
  const nlohmann::json& at(std::string_view key);
  const nlohmann::json& j_;
  std::string file_, path_;
  std::vector<std::string> seen_;
};

/// The keys every radar entry has, in the daemon's config and in the ASTERIX bridge's: "id"
/// (unique among `ids`), "name" (default "radar-<id>") and "site" with lat_deg, lon_deg and
/// height_m (WGS-84). The site object comes back unfinished, for the caller's own keys.
struct RadarEntry {
  SensorId id = 0;
  std::string name;
  Geodetic site;
};
std::pair<RadarEntry, JsonObject> read_radar_entry(JsonObject& r, std::set<SensorId>& ids);

}  // namespace radreg
