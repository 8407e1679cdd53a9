// Random value records for the encoder round-trip and synthetic tshark tests. Every item is
// present with probability p_item; values are exact multiples of each item's LSB over its whole
// representable range, so decode(encode(x)) must give x back exactly.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "asterix/cat001.hpp"
#include "asterix/cat002.hpp"
#include "asterix/cat021.hpp"
#include "asterix/cat034.hpp"
#include "asterix/cat048.hpp"
#include "asterix/cat062.hpp"
#include "asterix/wire.hpp"

namespace asterix_test {

class RandomRecords {
 public:
  explicit RandomRecords(unsigned seed, double p_item = 0.8) : rng_(seed), p_(p_item) {}

  radreg::asterix::cat048::Record cat048() {
    using namespace radreg::asterix;
    cat048::Record r;
    if (has()) r.data_source = DataSourceId{u8(), u8()};
    if (has()) r.time_of_day_s = uint_(0, 86400 * 128 - 1) / 128.0;
    if (has()) {
      cat048::TargetReportDescriptor d;
      d.typ = bits(3);
      d.sim = bit(); d.rdp = bit(); d.spi = bit(); d.rab = bit();
      if (has()) {
        d.tst = bit(); d.err = bit(); d.xpp = bit(); d.me = bit(); d.mi = bit();
        d.foe_fri = bits(2);
        if (has()) { d.adsb = bits(2); d.scn = bits(2); d.pai = bits(2); }
      }
      r.descriptor = d;
    }
    if (has()) r.polar = cat048::PolarPosition{uint_(0, 65535) / 256.0, uint_(0, 65535) * (360.0 / 65536)};
    if (has()) r.mode_3a = cat048::Mode3A{bit(), bit(), bit(), static_cast<std::uint16_t>(bits(12))};
    if (has()) r.flight_level = cat048::FlightLevel{bit(), bit(), int_(-8192, 8191) / 4.0};
    if (has()) {
      cat048::PlotCharacteristics p;
      if (bit()) p.srl_deg = uint_(0, 255) * (360.0 / 8192);
      if (bit()) p.srr = u8();
      if (bit()) p.sam_dbm = int_(-128, 127);
      if (bit()) p.prl_deg = uint_(0, 255) * (360.0 / 8192);
      if (bit()) p.pam_dbm = int_(-128, 127);
      if (bit()) p.rpd_nm = int_(-128, 127) / 256.0;
      if (bit()) p.apd_deg = int_(-128, 127) * (360.0 / 16384);
      r.plot = p;
    }
    if (has()) r.aircraft_address = bits(24);
    if (has()) r.aircraft_id = callsign();
    if (has()) r.track_number = static_cast<std::uint16_t>(bits(12));
    if (has()) r.cartesian = cat048::CartesianPosition{int_(-32768, 32767) / 128.0, int_(-32768, 32767) / 128.0};
    if (has()) r.velocity = cat048::PolarVelocity{uint_(0, 65535) / 16384.0, uint_(0, 65535) * (360.0 / 65536)};
    if (has()) {
      cat048::TrackStatus t;
      t.cnf = bit(); t.rad = bits(2); t.dou = bit(); t.mah = bit(); t.cdm = bits(2);
      if (has()) { t.tre = bit(); t.gho = bit(); t.sup = bit(); t.tcc = bit(); }
      r.track_status = t;
    }
    if (has()) r.height_3d_ft = int_(-8192, 8191) * 25.0;
    ensure_one(r);
    return r;
  }

  radreg::asterix::cat021::Record cat021() {
    using namespace radreg::asterix;
    cat021::Record r;
    if (has()) r.data_source = DataSourceId{u8(), u8()};
    if (has()) {
      cat021::TargetReportDescriptor d;
      d.atp = bits(3); d.arc = bits(2); d.rc = bit(); d.rab = bit();
      if (has()) {
        d.dcr = bit(); d.gbs = bit(); d.sim = bit(); d.tst = bit(); d.saa = bit(); d.cl = bits(2);
        if (has()) { d.llc = bit(); d.ipc = bit(); d.nogo = bit(); d.cpr = bit(); d.ldpj = bit(); d.rcf = bit(); }
      }
      r.descriptor = d;
    }
    if (has()) r.toa_position_s = uint_(0, 86400 * 128 - 1) / 128.0;
    if (has()) r.tomr_position_s = uint_(0, 86400 * 128 - 1) / 128.0;
    if (has()) r.tomr_velocity_s = uint_(0, 86400 * 128 - 1) / 128.0;
    if (has()) r.position = cat021::Position{int_(-4194304, 4194304) * (180.0 / 8388608),
                                             int_(-8388608, 8388607) * (180.0 / 8388608)};
    if (has()) r.position_hr = cat021::Position{int_(-536870912, 536870912) * (180.0 / 1073741824),
                                                int_(-1073741824, 1073741823) * (180.0 / 1073741824)};
    // I021/140 and I021/145 over the specification's limits (the encoder refuses values beyond
    // them): [-1500, 150000) ft and [-15, 1500) FL.
    if (has()) r.geometric_height_ft = int_(-240, 23999) * 6.25;
    if (has()) r.flight_level = int_(-60, 5999) / 4.0;
    if (has()) r.target_address = bits(24);
    if (has()) r.target_id = callsign();
    if (has()) {
      cat021::QualityIndicators q;
      q.nucr_nacv = bits(3); q.nucp_nic = bits(4);
      if (has()) {
        q.nic_baro = bit(); q.sil = bits(2); q.nacp = bits(4);
        if (has()) {
          q.sil_supplement = bit(); q.sda = bits(2); q.gva = bits(2);
          if (has()) q.pic = bits(4);
        }
      }
      r.quality = q;
    }
    if (has()) r.baro_vertical_rate = cat021::VerticalRate{bit(), int_(-16384, 16383) * 6.25};
    if (has()) r.geo_vertical_rate = cat021::VerticalRate{bit(), int_(-16384, 16383) * 6.25};
    if (has()) r.ground_vector = cat021::GroundVector{bit(), uint_(0, 32767) / 16384.0,
                                                      uint_(0, 65535) * (360.0 / 65536)};
    ensure_one(r);
    return r;
  }

  radreg::asterix::cat034::Record cat034() {
    using namespace radreg::asterix;
    cat034::Record r;
    if (has()) r.data_source = DataSourceId{u8(), u8()};
    if (has()) r.message_type = static_cast<std::uint8_t>(uint_(1, 4));
    if (has()) r.time_of_day_s = uint_(0, 86400 * 128 - 1) / 128.0;
    if (has()) r.sector_azimuth_deg = uint_(0, 255) * (360.0 / 256);
    if (has()) r.antenna_period_s = uint_(0, 65535) / 128.0;
    ensure_one(r);
    return r;
  }

  /// A CAT001 plot (track = false) or track: only the items of that UAP.
  radreg::asterix::cat001::Record cat001(bool track) {
    using namespace radreg::asterix;
    cat001::Record r;
    if (has()) r.data_source = DataSourceId{u8(), u8()};
    cat001::TargetReportDescriptor d;  // always present: it selects the UAP
    d.track = track;
    d.sim = bit(); d.ssr_psr = bits(2); d.antenna_2 = bit(); d.spi = bit(); d.rab = bit();
    if (has()) { d.tst = bit(); d.ds1_ds2 = bits(2); d.me = bit(); d.mi = bit(); }
    r.descriptor = d;
    if (has()) r.polar = PolarPosition{uint_(0, 65535) / 128.0, uint_(0, 65535) * (360.0 / 65536)};
    if (has()) r.mode_3a = Mode3A{bit(), bit(), bit(), static_cast<std::uint16_t>(bits(12))};
    if (has()) r.flight_level = FlightLevel{bit(), bit(), int_(-8192, 8191) / 4.0};
    if (has()) r.plot_characteristics = seven_bit_list();
    if (has()) r.truncated_time_of_day_s = uint_(0, 65535) / 128.0;
    if (has()) r.mode_2 = Mode3A{bit(), bit(), bit(), static_cast<std::uint16_t>(bits(12))};
    if (has()) r.doppler_speed_nm_s = int_(-128, 127) / 256.0;
    if (has()) r.received_power_dbm = static_cast<int>(int_(-128, 127));
    if (has()) r.mode_3a_quality = pulses();
    if (has()) r.mode_2_quality = pulses();
    if (has()) {
      cat001::ModeCGray m;
      static_cast<cat001::PulseQuality&>(m) = pulses();
      m.not_validated = bit(); m.garbled = bit(); m.gray_code = static_cast<std::uint16_t>(bits(12));
      r.mode_c_gray = m;
    }
    if (has()) r.warnings = seven_bit_list();
    if (has()) r.x_pulse = cat001::XPulse{bit(), bit(), bit()};
    if (track) {
      if (has()) r.track_plot_number = static_cast<std::uint16_t>(bits(16));
      if (has()) r.cartesian = CartesianPosition{int_(-32768, 32767) / 64.0, int_(-32768, 32767) / 64.0};
      if (has()) r.velocity = PolarVelocity{uint_(0, 65535) / 16384.0, uint_(0, 65535) * (360.0 / 65536)};
      if (has()) {
        cat001::TrackStatus t;
        t.tentative = bit(); t.ssr = bit(); t.manoeuvre = bit(); t.doubtful = bit(); t.rdp_chain_2 = bit();
        t.ghost = bit(); t.last_report = bit();
        r.track_status = t;
      }
      if (has()) r.track_quality = seven_bit_list();
    }
    return r;
  }

  radreg::asterix::cat002::Record cat002() {
    using namespace radreg::asterix;
    cat002::Record r;
    if (has()) r.data_source = DataSourceId{u8(), u8()};
    if (has()) r.message_type = static_cast<std::uint8_t>(uint_(1, 9));
    if (has()) r.sector_azimuth_deg = uint_(0, 255) * (360.0 / 256);
    if (has()) r.time_of_day_s = uint_(0, 86400 * 128 - 1) / 128.0;
    if (has()) r.antenna_period_s = uint_(0, 65535) / 128.0;
    if (has()) r.station_status = seven_bit_list();
    if (has()) r.processing_mode = seven_bit_list();
    if (has()) {
      std::vector<cat002::PlotCount> counts(uint_(0, 4));
      for (auto& c : counts) c = cat002::PlotCount{bit(), static_cast<std::uint8_t>(bits(5)), static_cast<std::uint16_t>(bits(10))};
      r.plot_counts = counts;
    }
    if (has())
      r.dynamic_window = cat002::PolarWindow{uint_(0, 65535) / 128.0, uint_(0, 65535) / 128.0,
                                             uint_(0, 65535) * (360.0 / 65536), uint_(0, 65535) * (360.0 / 65536)};
    if (has()) r.collimation_error = cat002::CollimationError{int_(-128, 127) / 128.0, int_(-128, 127) * (360.0 / 16384)};
    if (has()) r.warnings = seven_bit_list();
    ensure_one(r);
    return r;
  }

  /// A CAT062 record, every value within the specification's limits.
  radreg::asterix::cat062::Record cat062() {
    using namespace radreg::asterix;
    cat062::Record r;
    if (has()) r.data_source = DataSourceId{u8(), u8()};
    if (has()) r.service_id = u8();
    if (has()) r.time_of_track_s = uint_(0, 86400 * 128 - 1) / 128.0;
    if (has()) r.position = cat062::Position{int_(-16777216, 16777216) * (180.0 / 33554432),
                                             int_(-33554432, 33554431) * (180.0 / 33554432)};
    if (has()) r.cartesian = cat062::XY{int_(-8388608, 8388607) * 0.5, int_(-8388608, 8388607) * 0.5};
    if (has()) r.velocity = cat062::XY{int_(-32768, 32767) * 0.25, int_(-32768, 32767) * 0.25};
    if (has()) r.acceleration = cat062::XY{int_(-128, 127) * 0.25, int_(-128, 127) * 0.25};
    if (has()) r.mode_3a = cat062::Mode3A{bit(), bit(), bit(), static_cast<std::uint16_t>(bits(12))};
    if (has()) {
      cat062::AircraftDerivedData a;
      if (bit()) a.address = bits(24);
      if (bit()) a.callsign = callsign();
      if (bit()) a.magnetic_heading_deg = uint_(0, 65535) * (360.0 / 65536);
      if (bit()) a.true_airspeed_kt = uint_(0, 2046);
      if (bit()) a.baro_vertical_rate_ft_min = int_(-32768, 32767) * 6.25;
      if (bit()) a.geo_vertical_rate_ft_min = int_(-32768, 32767) * 6.25;
      if (bit()) a.track_angle_deg = uint_(0, 65535) * (360.0 / 65536);
      if (bit()) a.ground_speed_nm_s = int_(-32768, 32767) / 16384.0;
      r.aircraft = a;
    }
    if (has()) r.track_number = static_cast<std::uint16_t>(bits(16));
    if (has()) {
      cat062::TrackStatus t;
      t.mon = bit(); t.spi = bit(); t.mrh = bit(); t.src = bits(3); t.cnf = bit();
      if (has()) {
        t.sim = bit(); t.tse = bit(); t.tsb = bit(); t.fpc = bit(); t.aff = bit(); t.stp = bit(); t.kos = bit();
        if (has()) {
          t.ama = bit(); t.md4 = bits(2); t.me = bit(); t.mi = bit(); t.md5 = bits(2);
          if (has()) {
            t.cst = bit(); t.psr = bit(); t.ssr = bit(); t.mds = bit(); t.ads = bit(); t.suc = bit(); t.aac = bit();
            if (has()) {
              t.sds = bits(2); t.ems = bits(3); t.pft = bit(); t.fplt = bit();
              if (has()) { t.dupt = bit(); t.dupf = bit(); t.dupm = bit(); t.sfc = bit(); t.idd = bit(); t.iec = bit(); }
            }
          }
        }
      }
      r.status = t;
    }
    if (has()) {
      cat062::UpdateAges g;
      for (auto* age : {&g.track_s, &g.psr_s, &g.ssr_s, &g.mode_s_s, &g.adsb_es_s, &g.adsb_vdl_s, &g.adsb_uat_s,
                        &g.loop_s, &g.mlat_s})
        if (bit()) *age = uint_(0, 255) / 4.0;
      if (bit()) g.ads_c_s = uint_(0, 65535) / 4.0;
      r.update_ages = g;
    }
    if (has()) r.movement = cat062::ModeOfMovement{static_cast<std::uint8_t>(bits(2)), static_cast<std::uint8_t>(bits(2)),
                                                   static_cast<std::uint8_t>(bits(2)), bit()};
    if (has()) r.measured_fl = int_(-60, 6000) / 4.0;
    if (has()) r.geometric_altitude_ft = int_(-240, 24000) * 6.25;
    if (has()) r.barometric_altitude = cat062::BarometricAltitude{bit(), int_(-60, 6000) / 4.0};
    if (has()) r.rate_of_climb_ft_min = int_(-32768, 32767) * 6.25;
    ensure_one(r);
    return r;
  }

  std::mt19937& rng() { return rng_; }

 private:
  bool has() { return std::uniform_real_distribution<double>(0, 1)(rng_) < p_; }
  bool bit() { return rng_() & 1; }
  std::uint32_t bits(int n) { return rng_() & ((1u << n) - 1); }
  std::uint8_t u8() { return static_cast<std::uint8_t>(rng_()); }
  std::int64_t int_(std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng_);
  }
  std::uint32_t uint_(std::uint32_t lo, std::uint32_t hi) {
    return std::uniform_int_distribution<std::uint32_t>(lo, hi)(rng_);
  }
  std::string callsign() {
    static const char kSet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 ";
    const int n = static_cast<int>(uint_(0, 8));
    std::string s;
    for (int i = 0; i < n; ++i) s += kSet[uint_(0, sizeof(kSet) - 2)];
    while (!s.empty() && s.back() == ' ') s.pop_back();  // the decoder cuts trailing spaces
    return s;
  }
  std::vector<std::uint8_t> seven_bit_list() {
    std::vector<std::uint8_t> v(uint_(1, 3));
    for (auto& x : v) x = static_cast<std::uint8_t>(bits(7));
    return v;
  }
  radreg::asterix::cat001::PulseQuality pulses() {
    return {bit(), bit(), bit(), bit(), bit(), bit(), bit(), bit(), bit(), bit(), bit(), bit()};
  }
  /// A record needs at least one item: give it a data source if it has nothing else.
  template <typename Rec>
  void ensure_one(Rec& r) {
    if (r == Rec{}) r.data_source = radreg::asterix::DataSourceId{u8(), u8()};
  }

  std::mt19937 rng_;
  double p_;
};

}  // namespace asterix_test
