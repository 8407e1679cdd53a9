#include "sim/scenario.hpp"

namespace radreg {

const char* to_string(AdsbFaultKind kind) {
  switch (kind) {
    case AdsbFaultKind::kNone: return "none";
    case AdsbFaultKind::kPositionOffset: return "position_offset";
    case AdsbFaultKind::kTimeOffset: return "time_offset";
    case AdsbFaultKind::kBaroAsGeometric: return "baro_as_geometric";
    case AdsbFaultKind::kDegraded: return "degraded";
    case AdsbFaultKind::kGhost: return "ghost";
  }
  return "none";
}

}  // namespace radreg
