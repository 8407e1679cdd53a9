#include "geo/correction.hpp"

#include "geo/frames.hpp"

namespace radreg {

Corrected correct(const Bias& bias, Time time, const Polar& m) {
  Corrected c{time, m};
  switch (bias.model) {
    case BiasModel::kNone:
      break;
    case BiasModel::kRigid:
      c.polar = enu_to_polar(bias.rigid.rotation.transpose() * (polar_to_enu(m) - bias.rigid.translation_m));
      break;
    case BiasModel::kPolar: {
      const PolarBias& b = bias.polar;
      c.time = time - b.time_offset_s;
      c.polar.range_m = (m.range_m - b.range_offset_m) / b.range_gain;
      c.polar.azimuth_deg = wrap_360(m.azimuth_deg - b.azimuth_offset_deg);
      c.polar.elevation_deg = m.elevation_deg - b.elevation_offset_deg;
      break;
    }
  }
  return c;
}

Corrected distort(const Bias& bias, Time t, const Polar& p) {
  Corrected c{t, p};
  switch (bias.model) {
    case BiasModel::kNone:
      break;
    case BiasModel::kRigid:
      c.polar = enu_to_polar(bias.rigid.rotation * polar_to_enu(p) + bias.rigid.translation_m);
      break;
    case BiasModel::kPolar: {
      const PolarBias& b = bias.polar;
      c.time = t + b.time_offset_s;
      c.polar.range_m = b.range_gain * p.range_m + b.range_offset_m;
      c.polar.azimuth_deg = wrap_360(p.azimuth_deg + b.azimuth_offset_deg);
      c.polar.elevation_deg = p.elevation_deg + b.elevation_offset_deg;
      break;
    }
  }
  return c;
}

}  // namespace radreg
