#include "io/recording.hpp"

#include <fstream>
#include <stdexcept>

namespace radreg {

nlohmann::json to_json(const FilteredTrack& t) {
  nlohmann::json j;
  j["topic"] = "FilteredTrack";
  j["sensor"] = t.sensor;
  j["track"] = t.track_number;
  j["t"] = t.time;
  j["enu_m"] = {t.enu_m.x(), t.enu_m.y(), t.enu_m.z()};
  j["vel_enu_mps"] = {t.vel_enu_mps.x(), t.vel_enu_mps.y(), t.vel_enu_mps.z()};
  j["lat_deg"] = t.position.lat_deg;
  j["lon_deg"] = t.position.lon_deg;
  j["height_m"] = t.position.height_m;
  j["range_m"] = t.polar.range_m;
  j["azimuth_deg"] = t.polar.azimuth_deg;
  j["elevation_deg"] = t.polar.elevation_deg;
  j["associated"] = t.associated;
  j["icao24"] = t.icao24;
  j["bias_version"] = t.bias_version;
  j["cov_diag"] = {t.cov(0, 0), t.cov(1, 1), t.cov(2, 2), t.cov(3, 3), t.cov(4, 4), t.cov(5, 5)};
  return j;
}

FilteredTrack track_from_json(const nlohmann::json& j) {
  FilteredTrack t;
  t.sensor = j.at("sensor").get<SensorId>();
  t.track_number = j.at("track").get<TrackNumber>();
  t.time = j.at("t").get<double>();
  for (int i = 0; i < 3; ++i) {
    t.enu_m[i] = j.at("enu_m").at(static_cast<std::size_t>(i)).get<double>();
    t.vel_enu_mps[i] = j.at("vel_enu_mps").at(static_cast<std::size_t>(i)).get<double>();
  }
  t.position = {j.at("lat_deg").get<double>(), j.at("lon_deg").get<double>(), j.at("height_m").get<double>()};
  t.polar = {j.at("range_m").get<double>(), j.at("azimuth_deg").get<double>(), j.at("elevation_deg").get<double>()};
  t.associated = j.at("associated").get<bool>();
  t.icao24 = j.at("icao24").get<Icao24>();
  t.bias_version = j.at("bias_version").get<std::uint32_t>();
  for (int i = 0; i < 6; ++i) t.cov(i, i) = j.at("cov_diag").at(static_cast<std::size_t>(i)).get<double>();
  return t;
}

nlohmann::json to_json(const BiasEstimate& b) {
  nlohmann::json j;
  j["topic"] = "BiasEstimate";
  j["sensor"] = b.sensor;
  j["version"] = b.version;
  j["computed"] = b.computed;
  j["valid_from"] = b.valid_from;
  j["valid_to"] = b.valid_to;
  j["method"] = b.method;
  j["model"] = static_cast<int>(b.bias.model);
  std::vector<double> r(b.bias.rigid.rotation.data(), b.bias.rigid.rotation.data() + 9);  // column-major
  j["rotation_colmajor"] = r;
  j["translation_m"] = {b.bias.rigid.translation_m.x(), b.bias.rigid.translation_m.y(), b.bias.rigid.translation_m.z()};
  const auto& p = b.bias.polar;
  j["polar"] = {p.range_offset_m, p.range_gain, p.azimuth_offset_deg, p.elevation_offset_deg, p.time_offset_s};
  j["polar_sigma"] = b.polar_sigma;
  j["polar_sqrt_crlb"] = b.polar_sqrt_crlb;
  j["polar_held"] = b.polar_held;
  std::vector<double> cov(b.rigid_cov.data(), b.rigid_cov.data() + 36);
  j["rigid_cov_colmajor"] = cov;
  j["rigid_sqrt_crlb"] = b.rigid_sqrt_crlb;
  j["tracks_used"] = b.tracks_used;
  j["points_used"] = b.points_used;
  j["residual_before_m"] = b.residual_before_m;
  j["residual_after_m"] = b.residual_after_m;
  return j;
}

BiasEstimate bias_from_json(const nlohmann::json& j) {
  BiasEstimate b;
  b.sensor = j.at("sensor").get<SensorId>();
  b.version = j.at("version").get<std::uint32_t>();
  b.computed = j.at("computed").get<double>();
  b.valid_from = j.at("valid_from").get<double>();
  b.valid_to = j.at("valid_to").get<double>();
  b.method = j.at("method").get<std::string>();
  b.bias.model = static_cast<BiasModel>(j.at("model").get<int>());
  const auto r = j.at("rotation_colmajor").get<std::vector<double>>();
  if (r.size() != 9) throw std::runtime_error("rotation must have 9 elements");
  b.bias.rigid.rotation = Eigen::Map<const Eigen::Matrix3d>(r.data());
  for (int i = 0; i < 3; ++i) b.bias.rigid.translation_m[i] = j.at("translation_m").at(static_cast<std::size_t>(i)).get<double>();
  const auto p = j.at("polar").get<std::vector<double>>();
  if (p.size() != 5) throw std::runtime_error("polar must have 5 elements");
  b.bias.polar = {p[0], p[1], p[2], p[3], p[4]};
  b.polar_sigma = j.at("polar_sigma").get<PolarArray<double>>();
  b.polar_sqrt_crlb = j.at("polar_sqrt_crlb").get<PolarArray<double>>();
  b.polar_held = j.at("polar_held").get<PolarArray<bool>>();
  if (j.contains("rigid_cov_colmajor")) {
    const auto c = j.at("rigid_cov_colmajor").get<std::vector<double>>();
    if (c.size() != 36) throw std::runtime_error("rigid_cov_colmajor must have 36 elements");
    b.rigid_cov = Eigen::Map<const Eigen::Matrix<double, 6, 6>>(c.data());
  }
  if (j.contains("rigid_sqrt_crlb")) b.rigid_sqrt_crlb = j.at("rigid_sqrt_crlb").get<std::array<double, 6>>();
  b.tracks_used = j.at("tracks_used").get<std::uint32_t>();
  b.points_used = j.at("points_used").get<std::uint32_t>();
  b.residual_before_m = j.at("residual_before_m").get<double>();
  b.residual_after_m = j.at("residual_after_m").get<double>();
  return b;
}

Recording read_recording(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open recording");
  Recording rec;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      const std::string topic = j.at("topic").get<std::string>();
      if (topic == "FilteredTrack") rec.tracks.push_back(track_from_json(j));
      else if (topic == "BiasEstimate") rec.biases.push_back(bias_from_json(j));
      else if (topic == "DaemonStatus") ++rec.status_lines;
      else ++rec.bad_lines;
    } catch (const std::exception&) {
      ++rec.bad_lines;
    }
  }
  return rec;
}

}  // namespace radreg
