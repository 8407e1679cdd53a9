// Why the ADS-B integrity checks (registration/adsb_integrity.hpp) left a flight out of the bias
// window. Its own header: the daemon's counters (and the tools reading them) need only this.
#pragma once

#include <cstdint>

#include "types/enum_names.hpp"

namespace radreg {

enum class IntegrityReason : std::uint8_t {
  kNone = 0,
  kNacp,           ///< NACp below the gate
  kNic,            ///< NIC below the gate
  kTimeBackwards,  ///< a report older than the flight's previous one
  kJump,           ///< a position jump no aircraft flies
  kClimb,          ///< a height change no aircraft climbs
  kDuplicate,      ///< two positions for one address at once
  kMeanResidual,   ///< its mean residual against the radar is inconsistent with the other flights'
  kSpread,         ///< its residual spread is inconsistent with the other flights'
};
inline constexpr int kIntegrityReasons = 9;  ///< including kNone
inline constexpr EnumName<IntegrityReason> kIntegrityReasonNames[] = {
    {IntegrityReason::kNone, "none"},
    {IntegrityReason::kNacp, "nacp"},
    {IntegrityReason::kNic, "nic"},
    {IntegrityReason::kTimeBackwards, "time_backwards"},
    {IntegrityReason::kJump, "jump"},
    {IntegrityReason::kClimb, "climb"},
    {IntegrityReason::kDuplicate, "duplicate_address"},
    {IntegrityReason::kMeanResidual, "mean_residual"},
    {IntegrityReason::kSpread, "spread"},
};

}  // namespace radreg
