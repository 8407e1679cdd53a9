#include "state.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "io/json_reader.hpp"
#include "registration/limits.hpp"

namespace radreg {

namespace {

// The state file's own format (not radreg-record's: a change of recordings never changes it).
// Version 2, named keys everywhere:
//   {"format":"radreg-bias-state","version":2,"radars":[{
//     "sensor":1, "site":{"lat_deg","lon_deg","height_m"},
//     "noise":{"range_sigma_m","azimuth_sigma_deg","elevation_sigma_deg"},
//     "estimate":{"version","computed","valid_from","valid_to","method","model":"none|rigid|polar",
//       "rigid":{"rotation_rowmajor":[9],"translation_m":[3],"cov_rowmajor":[36],"sqrt_crlb":[6]},
//       "polar":{"range_offset_m","range_gain","azimuth_offset_deg","elevation_offset_deg",
//                "time_offset_s","sigma":[5],"sqrt_crlb":[5],"held":[5]},
//       "tracks_used","points_used","residual_before_m","residual_after_m"}}]}
constexpr const char* kFormat = "radreg-bias-state";
constexpr int kStateVersion = 2;
constexpr std::size_t kMaxStateBytes = 16u << 20;

const char* model_name(BiasModel m) {
  switch (m) {
    case BiasModel::kRigid: return "rigid";
    case BiasModel::kPolar: return "polar";
    case BiasModel::kNone: break;
  }
  return "none";
}

nlohmann::json estimate_json(const BiasEstimate& b) {
  nlohmann::json j;
  j["version"] = b.version;
  j["computed"] = b.computed;
  j["valid_from"] = b.valid_from;
  j["valid_to"] = b.valid_to;
  j["method"] = b.method;
  j["model"] = model_name(b.bias.model);
  std::vector<double> rot(9), cov(36);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rot[static_cast<std::size_t>(3 * r + c)] = b.bias.rigid.rotation(r, c);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) cov[static_cast<std::size_t>(6 * r + c)] = b.rigid_cov(r, c);
  const auto& t = b.bias.rigid.translation_m;
  j["rigid"] = {{"rotation_rowmajor", rot}, {"translation_m", {t.x(), t.y(), t.z()}}, {"cov_rowmajor", cov},
                {"sqrt_crlb", b.rigid_sqrt_crlb}};
  const PolarBias& p = b.bias.polar;
  j["polar"] = {{"range_offset_m", p.range_offset_m}, {"range_gain", p.range_gain},
                {"azimuth_offset_deg", p.azimuth_offset_deg}, {"elevation_offset_deg", p.elevation_offset_deg},
                {"time_offset_s", p.time_offset_s}, {"sigma", b.polar_sigma}, {"sqrt_crlb", b.polar_sqrt_crlb},
                {"held", b.polar_held}};
  j["tracks_used"] = b.tracks_used;
  j["points_used"] = b.points_used;
  j["residual_before_m"] = b.residual_before_m;
  j["residual_after_m"] = b.residual_after_m;
  return j;
}

void booleans(JsonObject& o, std::string_view key, PolarArray<bool>& out, const nlohmann::json& raw) {
  if (!raw.contains(std::string(key))) o.fail(key, "required key is missing");
  const auto& v = raw.at(std::string(key));
  if (!v.is_array() || v.size() != out.size()) o.fail(key, "expected an array of 5 booleans");
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!v[i].is_boolean()) o.fail(key, "element " + std::to_string(i) + " is not a boolean");
    out[i] = v[i].get<bool>();
  }
  o.mark_read(key);
}

/// Printable ASCII only (a stored string reaches the log: no control characters, no newlines).
bool printable(const std::string& s) {
  for (unsigned char c : s)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

BiasEstimate estimate_from(JsonObject& e, const nlohmann::json& raw, SensorId id) {
  BiasEstimate b;
  b.sensor = id;
  b.version = static_cast<std::uint32_t>(e.integer("version", 1, 0x7fffffffLL));
  b.computed = e.number("computed", 0, 1e11);
  b.valid_from = e.number("valid_from", 0, 1e11);
  b.valid_to = e.number("valid_to", 0, 1e11);
  b.method = e.string("method");
  if (b.method.size() > 32 || !printable(b.method)) e.fail("method", "must be at most 32 printable characters");
  const std::string model = e.string("model");
  if (model == "rigid") b.bias.model = BiasModel::kRigid;
  else if (model == "polar") b.bias.model = BiasModel::kPolar;
  else if (model == "none") b.bias.model = BiasModel::kNone;
  else e.fail("model", "must be \"none\", \"rigid\" or \"polar\"");
  {
    JsonObject r = e.object("rigid");
    double rot[9], t[3], cov[36], crlb[6];
    r.numbers("rotation_rowmajor", rot, 9, -1.0, 1.0);
    r.numbers("translation_m", t, 3, -1e6, 1e6);
    r.numbers("cov_rowmajor", cov, 36, -1e12, 1e12);
    r.numbers("sqrt_crlb", crlb, 6, 0.0, 1e6);
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) b.bias.rigid.rotation(i, c) = rot[3 * i + c];
    b.bias.rigid.translation_m = {t[0], t[1], t[2]};
    for (int i = 0; i < 6; ++i)
      for (int c = 0; c < 6; ++c) b.rigid_cov(i, c) = cov[6 * i + c];
    for (std::size_t i = 0; i < 6; ++i) b.rigid_sqrt_crlb[i] = crlb[i];
    r.finish();
  }
  {
    JsonObject p = e.object("polar");
    PolarBias& pb = b.bias.polar;
    pb.range_offset_m = p.number("range_offset_m", -1e6, 1e6);
    pb.range_gain = p.number("range_gain", 0.5, 2.0);
    pb.azimuth_offset_deg = p.number("azimuth_offset_deg", -360, 360);
    pb.elevation_offset_deg = p.number("elevation_offset_deg", -90, 90);
    pb.time_offset_s = p.number("time_offset_s", -1e6, 1e6);
    p.numbers("sigma", b.polar_sigma.data(), kPolarParams, 0.0, 1e6);
    p.numbers("sqrt_crlb", b.polar_sqrt_crlb.data(), kPolarParams, 0.0, 1e6);
    booleans(p, "held", b.polar_held, raw.at("polar"));
    p.finish();
  }
  b.tracks_used = static_cast<std::uint32_t>(e.integer("tracks_used", 0, 0xffffffffLL));
  b.points_used = static_cast<std::uint32_t>(e.integer("points_used", 0, 0xffffffffLL));
  b.residual_before_m = e.number("residual_before_m", 0, 1e7);
  b.residual_after_m = e.number("residual_after_m", 0, 1e7);
  // the same limits as a fresh estimate (registration/limits.hpp): a proper rotation, finite and
  // plausible parameters of both models
  if (const auto why = check_bias(b.bias)) e.fail("model", "bias not plausible: " + *why);
  return b;
}

void write_all_and_sync(int fd, const std::string& path, const std::string& text) {
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
    off += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) throw std::runtime_error(path + ": fsync failed: " + std::strerror(errno));
}

/// Reads the state file without following a symlink and without blocking on a FIFO: only a
/// regular file of sane size is read. Returns false with `problem` set when it exists but cannot
/// be used; false with an empty problem when there is no file.
bool read_state_text(const std::string& path, std::string& text, std::string& problem) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return false;
    if (errno == ELOOP) problem = path + ": is a symbolic link, not read (the state file must be a regular file)";
    else problem = path + ": cannot be read (" + std::strerror(errno) + "); it is ignored and will be moved aside at the next save";
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    problem = path + ": is not a regular file, not read; it is ignored and will be moved aside at the next save";
    return false;
  }
  if (static_cast<std::size_t>(st.st_size) > kMaxStateBytes) {
    ::close(fd);
    problem = path + ": larger than " + std::to_string(kMaxStateBytes) + " bytes, not read";
    return false;
  }
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::read(fd, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    off += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(off);
  return true;
}

}  // namespace

std::string state_file(const std::string& dir) { return (std::filesystem::path(dir) / "bias-state.json").string(); }

void save_state(const std::string& dir, const std::map<SensorId, SavedBias>& entries) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kStateVersion;
  j["radars"] = nlohmann::json::array();
  for (const auto& [id, e] : entries) {
    nlohmann::json r;
    r["sensor"] = id;
    r["site"] = {{"lat_deg", e.site.lat_deg}, {"lon_deg", e.site.lon_deg}, {"height_m", e.site.height_m}};
    r["noise"] = {{"range_sigma_m", e.noise.range_sigma_m}, {"azimuth_sigma_deg", e.noise.azimuth_sigma_deg},
                  {"elevation_sigma_deg", e.noise.elevation_sigma_deg}};
    r["estimate"] = estimate_json(e.estimate);
    j["radars"].push_back(r);
  }
  const std::string final_path = state_file(dir);
  // An existing final path that is not a regular file (a FIFO, a directory, a link) is moved
  // aside, never written through.
  struct stat st {};
  if (::lstat(final_path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    const std::string aside = final_path + ".rejected";
    if (std::rename(final_path.c_str(), aside.c_str()) != 0)
      throw std::runtime_error(final_path + ": is not a regular file and cannot be moved aside");
  }
  // The temp file is created exclusively, never through a planted link: whatever is at the temp
  // path is removed first (unlink removes a link itself, not its target).
  const std::string tmp = final_path + ".tmp";
  if (::unlink(tmp.c_str()) != 0 && errno != ENOENT) throw std::runtime_error(tmp + ": cannot remove: " + std::strerror(errno));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error(tmp + ": cannot create: " + std::strerror(errno));
  try {
    write_all_and_sync(fd, tmp, j.dump(1));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  if (std::rename(tmp.c_str(), final_path.c_str()) != 0) throw std::runtime_error(final_path + ": rename failed");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

LoadedState load_state(const std::string& dir, const std::vector<RadarConfig>& radars) {
  LoadedState out;
  const std::string path = state_file(dir);
  std::string text, problem;
  if (!read_state_text(path, text, problem)) {
    if (!problem.empty()) {
      out.file_found = true;
      out.problems.push_back(problem);
    }
    return out;
  }
  out.file_found = true;
  nlohmann::json j;
  try {
    j = parse_json_text(text, path);
  } catch (const std::exception& e) {
    out.problems.push_back("corrupt state file ignored: " + std::string(e.what()));
    return out;
  }
  try {
    JsonObject root(j, path, "");
    if (!root.has("format") || !j.at("format").is_string() || j.at("format").get<std::string>() != kFormat) {
      out.problems.push_back(path + ": not a radreg bias state file (no \"format\": \"" + kFormat + "\"), ignored");
      return out;
    }
    (void)root.string("format");
    const long long version = root.integer("version", -(1LL << 40), 1LL << 40);
    if (version != kStateVersion) {
      out.problems.push_back(path + ": state version " + std::to_string(version) + " not understood (this radregd reads " +
                             std::to_string(kStateVersion) + "), ignored");
      return out;
    }
    const nlohmann::json& list = j.at("radars");
    std::size_t index = 0;
    root.each("radars", [&](JsonObject& r) {
      const nlohmann::json& raw = list.at(index++);
      const SensorId id = static_cast<SensorId>(r.integer("sensor", 0, 0xffffffffLL));
      const RadarConfig* rc = nullptr;
      for (const auto& c : radars)
        if (c.id == id) rc = &c;
      if (!rc) {
        out.problems.push_back(path + ": radar " + std::to_string(id) + " is not configured, its bias is ignored");
        r.ignore_rest();
        return;
      }
      SavedBias s;
      JsonObject site = r.object("site");
      s.site = {site.number("lat_deg", -90, 90), site.number("lon_deg", -180, 180), site.number("height_m", -500, 9000)};
      site.finish();
      if (std::abs(s.site.lat_deg - rc->site.lat_deg) > 1e-7 || std::abs(s.site.lon_deg - rc->site.lon_deg) > 1e-7 ||
          std::abs(s.site.height_m - rc->site.height_m) > 0.01) {
        out.problems.push_back(path + ": radar " + std::to_string(id) +
                               " was saved for another site than the configured one, its bias is ignored");
        r.ignore_rest();
        return;
      }
      JsonObject n = r.object("noise");
      s.noise = {n.number("range_sigma_m", 0.1, 10000), n.number("azimuth_sigma_deg", 1e-4, 10),
                 n.number("elevation_sigma_deg", 1e-4, 10)};
      n.finish();
      JsonObject e = r.object("estimate");
      s.estimate = estimate_from(e, raw.at("estimate"), id);
      e.finish();
      out.entries[id] = s;
    });
    root.finish();
  } catch (const std::exception& e) {
    out.entries.clear();
    out.problems.push_back("malformed state file ignored: " + std::string(e.what()));
  }
  return out;
}

}  // namespace radreg
