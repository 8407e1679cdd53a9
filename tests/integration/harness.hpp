// Shared set-up of the integration tests: a temporary folder, a DDS domain, a radregd config.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace radreg::test {

inline const std::string kBin = RADREG_BINARY_DIR;
inline const std::string kSrc = RADREG_SOURCE_DIR;

struct TestRun {
  std::filesystem::path dir;
  int domain;
  std::string profiles = kSrc + "/config/fastdds-loopback.xml";

  TestRun(const std::string& name, int dom) : domain(dom) {
    dir = std::filesystem::path(::testing::TempDir()) / ("radreg-" + name + "-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  /// Writes a radregd config for this run; `extra` is appended inside the top-level object.
  std::string config(const std::string& radars_json, const std::string& extra = "",
                     const std::string& time_reference = "data") const {
    const std::filesystem::path p = dir / "radregd.json";
    std::ofstream(p) << "{ \"instance\": \"test\", \"dds\": { \"domain_id\": " << domain << ", \"profiles_file\": \""
                     << profiles << "\" }, \"radars\": [" << radars_json << "],"
                     << " \"input\": { \"time_reference\": \"" << time_reference << "\" },"
                     << " \"bias\": { \"recompute_interval_s\": 0.5, \"min_new_pairs\": 200 }, \"status_period_s\": 0.2"
                     << extra << " }";
    return p.string();
  }
  std::vector<std::string> dds_args() const { return {"--domain", std::to_string(domain), "--profiles", profiles}; }
  std::string log(const std::string& name) const { return (dir / (name + ".log")).string(); }
};

inline std::string radar_json(int id, double lat, double lon, double h, double scan) {
  return "{ \"id\": " + std::to_string(id) + ", \"site\": { \"lat_deg\": " + std::to_string(lat) +
         ", \"lon_deg\": " + std::to_string(lon) + ", \"height_m\": " + std::to_string(h) +
         " }, \"scan_period_s\": " + std::to_string(scan) + " }";
}

inline std::vector<std::string> cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace radreg::test
