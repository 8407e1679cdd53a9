// Re-emitting received ASTERIX records: the same record with some items replaced or added and
// every other item copied octet for octet, including the items radreg does not decode (for a
// legacy tracker downstream that must get the record it would have got, only registered).
// Pure: bytes in, bytes out.
//
// What a bridge keeps of a decoded record it may forward: its octets. DecodedRecord gives
// where they are in the decoded buffer (record_octets(): no copy, valid while the buffer is);
// raw_record() copies them into a RawRecord (one small vector) to forward it later. The
// decoded value itself is not needed: re-emitting decodes the original again to find its items.
//
// Uses: corrected CAT048 plots (encode_corrected_plot); CAT034 and CAT002 north and sector
// messages passed through unchanged (reemit with an empty replacement); any category's record
// with items replaced (reemit).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "asterix/decoder.hpp"
#include "asterix/encoder.hpp"

namespace radreg::asterix {

/// A received record, kept octet for octet.
struct RawRecord {
  std::uint8_t category = 0;
  std::vector<std::uint8_t> octets;  ///< FSPEC and items, exactly as in the data block
  std::span<const std::uint8_t> view() const { return octets; }
};

/// The octets of the decoded record `d` in `buffer`, the bytes given to decode() (`base_offset`
/// as given there). Empty if `d` does not lie in `buffer`.
std::span<const std::uint8_t> record_octets(std::span<const std::uint8_t> buffer, const DecodedRecord& d,
                                            std::size_t base_offset = 0);
/// The same, copied.
RawRecord raw_record(std::span<const std::uint8_t> buffer, const DecodedRecord& d, std::size_t base_offset = 0);

namespace detail {
std::optional<EncodeError> reemit(int category, std::span<const std::uint8_t> original, void* scratch,
                                  const void* replace, std::vector<std::uint8_t>& out);
}  // namespace detail

/// Append the received record `original` (one record of R's category: FSPEC and items, as
/// received) with every item present in `replace` encoded from it, replacing the received item
/// or added if it was absent, and every other item of `original` copied octet for octet. The
/// FSPEC is rebuilt. An empty `replace` (R{}) gives `original` back unchanged: pass-through.
/// Nothing is appended on error: `original` is not exactly one valid record, a replacement
/// value cannot be encoded, or (CAT001) the replacement changes TYP or holds an item of the
/// other UAP.
template <AsterixRecord R>
std::optional<EncodeError> reemit(std::span<const std::uint8_t> original, const R& replace,
                                  std::vector<std::uint8_t>& out) {
  R scratch{};
  const std::size_t start = out.size();
  auto e = detail::reemit(R::kCategory, original, &scratch, &replace, out);
  if (e) out.resize(start);
  return e;
}

namespace cat048 {

/// What registration changes in a CAT048 plot it forwards. Everything else of the record stays
/// as received; note that I042 and I200, when the radar sent them, still describe its own
/// (uncorrected) position and velocity: replace them too with reemit() if the consumer uses them.
struct PlotCorrection {
  PolarPosition polar;  ///< I048/040, replaced: corrected slant range (NM) and azimuth (deg)
  std::optional<std::uint16_t> track_number;  ///< I048/161 set (12 bits), else as received
  std::optional<Icao24> aircraft_address;     ///< I048/220 set where known, else as received
  std::optional<std::string> aircraft_id;     ///< I048/240 set where known, else as received
};

}  // namespace cat048

/// Append the received CAT048 record `original` with `c` applied (see PlotCorrection).
std::optional<EncodeError> encode_corrected_plot(std::span<const std::uint8_t> original,
                                                 const cat048::PlotCorrection& c, std::vector<std::uint8_t>& out);

}  // namespace radreg::asterix
