// The counters radregd publishes on DaemonStatus, from one list: the enum, its names on the topic,
// and how the others (radreg-mon, radreg-bench, the test probe) find them — by enum, never by a
// string they would have to spell again (a renamed counter then fails to compile instead of
// silently reading 0). Header-only: the tools include it without linking the daemon.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string_view>

#include "association/associator.hpp"
#include "registration/integrity_reason.hpp"
#include "types/enum_names.hpp"
#include "validate.hpp"

namespace radreg {

enum class Counter : std::uint16_t {
  kPlotReceived,
  kPlotAccepted,
  kPlotRejectedFirst,  // plot.rejected.<reason>, in Reject order from kNonFinite
  kPlotRejectedLast = kPlotRejectedFirst + static_cast<int>(Reject::kCount) - 2,
  kAdsbReceived,
  kAdsbAccepted,
  kAdsbRejectedFirst,
  kAdsbRejectedLast = kAdsbRejectedFirst + static_cast<int>(Reject::kCount) - 2,
  kPlotHeld,
  kTrackPublished,
  kTrackRenumbered,
  kTrackTentative,
  kTrackConfirmed,
  kTrackDeleted,
  kTrackTentativeFailed,
  kTrackDuplicate,
  kTrackTentativeCapped,
  kTrackAddressConflict,
  kTrackManoeuvreGated,
  kTrackIdentityDoubts,
  kTrackCapped,
  kTrackTimeResets,
  kTrackEnded,
  kTrackUnregisterErrors,
  kTrackWriteRefused,
  kBiasPublished,
  kBiasAttempts,
  kBiasRejectedByGuard,
  kStatusPublished,
  kAssociationStarted,
  kAssociationEndedFirst,  // association.ended.<reason>, AssociationEndReason order from kTmpBelowThreshold
  kAssociationEndedLast = kAssociationEndedFirst + kAssociationEndReasons - 2,
  kAssociationInboxDropped,
  kIntegrityExcludedFirst,  // integrity.excluded.<reason>, IntegrityReason order from kNacp
  kIntegrityExcludedLast = kIntegrityExcludedFirst + kIntegrityReasons - 2,
  kIntegrityExcludedFlights,
  kIntegrityExcludedPairs,
  kAssociationAddressDisagreements,
  kAssociationAddressOutOfGate,
  kStateSaved,
  kStateSaveErrors,
  kStateRestored,
  kStateIgnored,
  kConfigReloads,
  kConfigReloadErrors,
  kCount
};
inline constexpr std::size_t kCounterCount = static_cast<std::size_t>(Counter::kCount);

constexpr Counter plot_rejected(Reject r) {
  return static_cast<Counter>(static_cast<int>(Counter::kPlotRejectedFirst) + static_cast<int>(r) - 1);
}
constexpr Counter adsb_rejected(Reject r) {
  return static_cast<Counter>(static_cast<int>(Counter::kAdsbRejectedFirst) + static_cast<int>(r) - 1);
}
constexpr Counter association_ended(AssociationEndReason r) {
  return static_cast<Counter>(static_cast<int>(Counter::kAssociationEndedFirst) + static_cast<int>(r) - 1);
}

constexpr Counter integrity_excluded(IntegrityReason r) {
  return static_cast<Counter>(static_cast<int>(Counter::kIntegrityExcludedFirst) + static_cast<int>(r) - 1);
}

namespace detail {
struct CounterNameTable {
  std::array<std::array<char, 48>, kCounterCount> names{};
  constexpr void set(Counter c, std::string_view a, std::string_view b = {}) {
    auto& n = names[static_cast<std::size_t>(c)];
    std::size_t k = 0;
    for (char ch : a) n[k++] = ch;
    for (char ch : b) n[k++] = ch;
  }
};
constexpr CounterNameTable make_counter_names() {
  CounterNameTable t;
  t.set(Counter::kPlotReceived, "plot.received");
  t.set(Counter::kPlotAccepted, "plot.accepted");
  t.set(Counter::kAdsbReceived, "adsb.received");
  t.set(Counter::kAdsbAccepted, "adsb.accepted");
  for (const auto& r : kRejectNames) {
    if (r.value == Reject::kNone) continue;
    t.set(plot_rejected(r.value), "plot.rejected.", r.name);
    t.set(adsb_rejected(r.value), "adsb.rejected.", r.name);
  }
  t.set(Counter::kPlotHeld, "plot.held");
  t.set(Counter::kTrackPublished, "track.published");
  t.set(Counter::kTrackRenumbered, "track.renumbered");
  t.set(Counter::kTrackTentative, "track.tentative_started");
  t.set(Counter::kTrackConfirmed, "track.own_confirmed");
  t.set(Counter::kTrackDeleted, "track.own_deleted");
  t.set(Counter::kTrackTentativeFailed, "track.tentative_failed");
  t.set(Counter::kTrackDuplicate, "track.duplicate_plots");
  t.set(Counter::kTrackTentativeCapped, "track.tentative_capped");
  t.set(Counter::kTrackAddressConflict, "track.address_conflicts");
  t.set(Counter::kTrackManoeuvreGated, "track.manoeuvre_gated");
  t.set(Counter::kTrackIdentityDoubts, "track.identity_doubts");
  t.set(Counter::kTrackCapped, "track.capped");
  t.set(Counter::kTrackTimeResets, "track.time_resets");
  t.set(Counter::kTrackEnded, "track.ended");
  t.set(Counter::kTrackUnregisterErrors, "track.unregister_errors");
  t.set(Counter::kTrackWriteRefused, "track.write_refused");
  t.set(Counter::kBiasPublished, "bias.published");
  t.set(Counter::kBiasAttempts, "bias.attempts");
  t.set(Counter::kBiasRejectedByGuard, "bias.rejected_by_guard");
  t.set(Counter::kStatusPublished, "status.published");
  t.set(Counter::kAssociationStarted, "association.started");
  for (const auto& r : kAssociationEndReasonNames) {
    if (r.value == AssociationEndReason::kNone) continue;
    t.set(association_ended(r.value), "association.ended.", r.name);
  }
  t.set(Counter::kAssociationInboxDropped, "association.inbox_dropped");
  for (const auto& r : kIntegrityReasonNames) {
    if (r.value == IntegrityReason::kNone) continue;
    t.set(integrity_excluded(r.value), "integrity.excluded.", r.name);
  }
  t.set(Counter::kIntegrityExcludedFlights, "integrity.excluded_flights_now");
  t.set(Counter::kIntegrityExcludedPairs, "integrity.excluded_pairs_now");
  t.set(Counter::kAssociationAddressDisagreements, "association.address_disagreements");
  t.set(Counter::kAssociationAddressOutOfGate, "association.address_out_of_gate");
  t.set(Counter::kStateSaved, "state.saved");
  t.set(Counter::kStateSaveErrors, "state.save_errors");
  t.set(Counter::kStateRestored, "state.restored");
  t.set(Counter::kStateIgnored, "state.ignored");
  t.set(Counter::kConfigReloads, "config.reloads");
  t.set(Counter::kConfigReloadErrors, "config.reload_errors");
  return t;
}
inline constexpr CounterNameTable kCounterNameTable = make_counter_names();
constexpr bool every_counter_named() {
  for (const auto& n : kCounterNameTable.names)
    if (n[0] == '\0') return false;
  return true;
}
static_assert(every_counter_named(), "a Counter has no name in make_counter_names()");
}  // namespace detail

/// The counter's name on the DaemonStatus topic, e.g. "plot.rejected.time_past".
inline std::string_view counter_name(Counter c) {
  return detail::kCounterNameTable.names[static_cast<std::size_t>(c)].data();
}

/// One atomic per counter (radregd's side).
class Counters {
 public:
  void add(Counter c, std::uint64_t n = 1) { v_[static_cast<std::size_t>(c)].fetch_add(n, std::memory_order_relaxed); }
  void set(Counter c, std::uint64_t n) { v_[static_cast<std::size_t>(c)].store(n, std::memory_order_relaxed); }
  std::uint64_t get(Counter c) const { return v_[static_cast<std::size_t>(c)].load(std::memory_order_relaxed); }

 private:
  std::array<std::atomic<std::uint64_t>, kCounterCount> v_{};
};

}  // namespace radreg
