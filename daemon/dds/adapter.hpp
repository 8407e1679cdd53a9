// The one adapter between the generated DDS types (idl/radreg.idl) and lib/'s value types.
#pragma once

#include "radreg.h"
#include "types/bias.hpp"
#include "types/samples.hpp"
#include "types/track.hpp"

namespace radreg::dds {

RadarPlot from_msg(const msg::RadarPlot& m);
AdsbReport from_msg(const msg::AdsbReport& m);
FilteredTrack from_msg(const msg::FilteredTrack& m);
BiasEstimate from_msg(const msg::BiasEstimate& m);

msg::RadarPlot to_msg(const RadarPlot& p);
msg::AdsbReport to_msg(const AdsbReport& a);
/// Fills `out` in place (no allocation on the hot path).
void to_msg(const FilteredTrack& t, double plot_received_unix_s, msg::FilteredTrack& out);
msg::BiasEstimate to_msg(const BiasEstimate& b);

}  // namespace radreg::dds
