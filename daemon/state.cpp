#include "state.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "common/recording.hpp"

namespace radreg {

namespace {
constexpr int kStateVersion = 1;

void write_all_and_sync(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error(path + ": cannot create");
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error(path + ": write failed");
    }
    off += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    throw std::runtime_error(path + ": fsync failed");
  }
  ::close(fd);
}
}  // namespace

std::string state_file(const std::string& dir) { return (std::filesystem::path(dir) / "bias-state.json").string(); }

void save_state(const std::string& dir, const std::map<SensorId, SavedBias>& entries) {
  nlohmann::json j;
  j["radreg_state_version"] = kStateVersion;
  j["radars"] = nlohmann::json::array();
  for (const auto& [id, e] : entries) {
    nlohmann::json r;
    r["sensor"] = id;
    r["site"] = {e.site.lat_deg, e.site.lon_deg, e.site.height_m};
    r["noise"] = {e.noise.range_sigma_m, e.noise.azimuth_sigma_deg, e.noise.elevation_sigma_deg};
    r["estimate"] = to_json(e.estimate);
    j["radars"].push_back(r);
  }
  const std::string final_path = state_file(dir);
  const std::string tmp = final_path + ".tmp";
  write_all_and_sync(tmp, j.dump(1));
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
  std::ifstream in(path);
  if (!in) return out;
  out.file_found = true;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    out.problems.push_back(path + ": corrupt state file ignored (" + e.what() + ")");
    return out;
  }
  try {
    if (j.at("radreg_state_version").get<int>() != kStateVersion) {
      out.problems.push_back(path + ": state version " + j.at("radreg_state_version").dump() + " not understood, ignored");
      return out;
    }
    for (const auto& r : j.at("radars")) {
      const SensorId id = r.at("sensor").get<SensorId>();
      const RadarConfig* rc = nullptr;
      for (const auto& c : radars)
        if (c.id == id) rc = &c;
      if (!rc) {
        out.problems.push_back(path + ": radar " + std::to_string(id) + " is not configured, its bias is ignored");
        continue;
      }
      SavedBias s;
      const auto site = r.at("site").get<std::vector<double>>();
      if (site.size() != 3) throw std::runtime_error("site must have 3 numbers");
      s.site = {site[0], site[1], site[2]};
      if (std::abs(s.site.lat_deg - rc->site.lat_deg) > 1e-7 || std::abs(s.site.lon_deg - rc->site.lon_deg) > 1e-7 ||
          std::abs(s.site.height_m - rc->site.height_m) > 0.01) {
        out.problems.push_back(path + ": radar " + std::to_string(id) +
                               " was saved for another site than the configured one, its bias is ignored");
        continue;
      }
      const auto n = r.at("noise").get<std::vector<double>>();
      if (n.size() != 3 || !(n[0] > 0) || !(n[1] > 0) || !(n[2] > 0)) throw std::runtime_error("bad noise entry");
      s.noise = {n[0], n[1], n[2]};
      s.estimate = bias_from_json(r.at("estimate"));
      if (s.estimate.sensor != id) throw std::runtime_error("sensor id mismatch inside entry");
      const auto& rot = s.estimate.bias.rigid.rotation;
      if (!rot.allFinite() || (rot.transpose() * rot - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
          !s.estimate.bias.rigid.translation_m.allFinite() || !std::isfinite(s.estimate.bias.polar.range_gain) ||
          s.estimate.bias.polar.range_gain <= 0.5 || s.estimate.bias.polar.range_gain >= 2.0)
        throw std::runtime_error("bias parameters out of range");
      out.entries[id] = s;
    }
  } catch (const std::exception& e) {
    out.entries.clear();
    out.problems.push_back(path + ": malformed state file ignored (" + e.what() + ")");
  }
  return out;
}

}  // namespace radreg
