// Decoded CAT048 fields equal the independently decoded CSVs beside the recordings, within each
// item's LSB; an empty CSV cell must be an absent item and vice versa.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>

#include "test_util.hpp"

using namespace radreg;
using namespace radreg::asterix;
using namespace asterix_test;

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' ');
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(' ');
  return s.substr(a, b - a + 1);
}

/// A numeric CSV column compared against an optional decoded value.
struct NumField {
  const char* column;
  double lsb;
  std::function<std::optional<double>(const cat048::Record&)> get;
};

const std::vector<NumField>& numeric_fields() {
  static const std::vector<NumField> f = {
      {"sac", 0.5, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.data_source) return std::nullopt;
         return r.data_source->sac;
       }},
      {"sic", 0.5, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.data_source) return std::nullopt;
         return r.data_source->sic;
       }},
      {"tod_s", 1.0 / 128, [](const cat048::Record& r) { return r.time_of_day_s; }},
      {"typ", 0.5, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.descriptor) return std::nullopt;
         return r.descriptor->typ;
       }},
      {"rho_nm", 1.0 / 256, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.polar) return std::nullopt;
         return r.polar->rho_nm;
       }},
      {"theta_deg", 360.0 / 65536, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.polar) return std::nullopt;
         return r.polar->theta_deg;
       }},
      {"fl", 0.25, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.flight_level) return std::nullopt;
         return r.flight_level->fl;
       }},
      {"track_num", 0.5, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.track_number) return std::nullopt;
         return *r.track_number;
       }},
      {"x_nm", 1.0 / 128, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.cartesian) return std::nullopt;
         return r.cartesian->x_nm;
       }},
      {"y_nm", 1.0 / 128, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.cartesian) return std::nullopt;
         return r.cartesian->y_nm;
       }},
      {"gs_kt", 3600.0 / 16384, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.velocity) return std::nullopt;
         return r.velocity->ground_speed_kt();
       }},
      {"heading_deg", 360.0 / 65536, [](const cat048::Record& r) -> std::optional<double> {
         if (!r.velocity) return std::nullopt;
         return r.velocity->heading_deg;
       }},
      {"height3d_ft", 25.0, [](const cat048::Record& r) { return r.height_3d_ft; }},
  };
  return f;
}

void compare_with_csv(const std::string& recording, const std::string& csv_name,
                      std::size_t expected_rows) {
  const Csv csv = read_csv(data_path(csv_name));
  const auto recs = cat048_records(recording);
  ASSERT_EQ(csv.rows.size(), expected_rows);
  ASSERT_EQ(recs.size(), csv.rows.size());

  std::map<std::string, std::size_t> matched, present;
  std::size_t mismatches = 0;
  auto fail = [&](std::size_t row, const std::string& col, const std::string& what) {
    if (++mismatches <= 20) ADD_FAILURE() << csv_name << " row " << row + 1 << " " << col << ": " << what;
  };

  for (std::size_t i = 0; i < recs.size(); ++i) {
    const auto& row = csv.rows[i];
    const auto& r = recs[i];
    ASSERT_EQ(row.size(), csv.header.size()) << "row " << i + 1;
    for (const auto& f : numeric_fields()) {
      const int c = csv.col(f.column);
      ASSERT_GE(c, 0) << f.column;
      const std::string& cell = row[c];
      const auto v = f.get(r);
      if (cell.empty() != !v.has_value()) {
        fail(i, f.column, "presence differs (csv '" + cell + "')");
        continue;
      }
      if (cell.empty()) continue;
      ++present[f.column];
      const double want = std::strtod(cell.c_str(), nullptr);
      if (std::abs(*v - want) <= f.lsb) ++matched[f.column];
      else fail(i, f.column, "decoded " + std::to_string(*v) + " csv " + cell);
    }
    // Mode 3/A: octal digits.
    {
      const std::string& cell = row[csv.col("mode3a_octal")];
      if (cell.empty() != !r.mode_3a.has_value()) {
        fail(i, "mode3a_octal", "presence differs");
      } else if (!cell.empty()) {
        ++present["mode3a_octal"];
        if (std::strtoul(cell.c_str(), nullptr, 8) == r.mode_3a->code) ++matched["mode3a_octal"];
        else fail(i, "mode3a_octal", "decoded " + std::to_string(r.mode_3a->code));
      }
    }
    // ICAO address: hex.
    {
      const std::string& cell = row[csv.col("icao24")];
      if (cell.empty() != !r.aircraft_address.has_value()) {
        fail(i, "icao24", "presence differs");
      } else if (!cell.empty()) {
        ++present["icao24"];
        if (std::strtoul(cell.c_str(), nullptr, 16) == *r.aircraft_address) ++matched["icao24"];
        else fail(i, "icao24", "decoded " + std::to_string(*r.aircraft_address));
      }
    }
    // Callsign: the CSV trims spaces on both sides; invalid characters are '#' in both.
    {
      const std::string& cell = row[csv.col("callsign")];
      const std::string got = r.aircraft_id ? trim(*r.aircraft_id) : "";
      if (!r.aircraft_id && !cell.empty()) {
        fail(i, "callsign", "absent, csv '" + cell + "'");
      } else if (r.aircraft_id) {
        ++present["callsign"];
        if (got == cell) ++matched["callsign"];
        else fail(i, "callsign", "decoded '" + got + "' csv '" + cell + "'");
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
  std::string summary;
  for (const auto& [col, n] : present) {
    EXPECT_EQ(matched[col], n) << col;
    summary += " " + col + "=" + std::to_string(matched[col]) + "/" + std::to_string(n);
  }
  std::cout << "[ csv      ] " << csv_name << ":" << summary << "\n";
  // Sanity: the comparison is not vacuous.
  EXPECT_EQ(present["tod_s"], expected_rows);
  EXPECT_GT(present["rho_nm"], expected_rows / 2);
}

}  // namespace

TEST(Csv, Spain79Min) {
  compare_with_csv(kGps79, "spain_sac20_sic4_cat048_cat034_79min.cat048.csv", 1830);
}

TEST(Csv, Spain6sMultiRadar) {
  compare_with_csv(kGps6s, "spain_sac20_multiradar_6s.cat048.csv", 770);
}

TEST(Csv, CroatiaPcap) {
  compare_with_csv(kPcap48, "croatiacontrol_cat034_048.cat048.csv", 128);
}
