// ASTERIX encoder for the records of every supported category (cat001.hpp, cat002.hpp,
// cat021.hpp, cat034.hpp, cat048.hpp, cat062.hpp), e.g. for a simulator emitting radar plots
// and ADS-B reports, or for tests. Pure: bytes out, no I/O, no throw. The item tables it uses
// are the decoder's (each item is described once, see common.hpp).
//
// Each present optional item is written in UAP order with the minimal FSPEC; quantities are
// rounded to the nearest LSB; extended items get only the extensions needed for their non-zero
// fields. decode(encode(x)) == x holds for every x whose values are exact LSB multiples within
// range, and within half an LSB otherwise (angles are wrapped into [0, 360)). A value the item
// cannot represent, or outside the specification's limits (out of range, not finite, too many
// bits), is an EncodeError and nothing is appended to the output. CAT001: the record's
// I001/020 TYP chooses the plot or track UAP; an item of the other UAP is an error.
//
// To re-emit a received record with some items changed and the others passed through octet
// for octet (corrected plots, CAT034/CAT002 pass-through), see passthrough.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "asterix/cat001.hpp"
#include "asterix/cat002.hpp"
#include "asterix/cat021.hpp"
#include "asterix/cat034.hpp"
#include "asterix/cat048.hpp"
#include "asterix/cat062.hpp"
#include "asterix/error.hpp"

namespace radreg::asterix {

/// A Record type of a supported category (cat048::Record, cat001::Record, ...).
template <class R>
concept AsterixRecord = requires { R::kCategory; };

namespace detail {
std::optional<EncodeError> encode_record(int category, const void* record, std::vector<std::uint8_t>& out);
/// Appends CAT and a LEN placeholder; returns where the block starts.
std::size_t begin_block(int category, std::vector<std::uint8_t>& out);
/// Writes LEN of the block started at `start`, or removes it (too long) and says why.
std::optional<EncodeError> end_block(int category, std::size_t start, std::vector<std::uint8_t>& out);
}  // namespace detail

/// Append one record (FSPEC + items) to `out`. A record with no item present is an error.
template <AsterixRecord R>
std::optional<EncodeError> encode_record(const R& r, std::vector<std::uint8_t>& out) {
  return detail::encode_record(R::kCategory, &r, out);
}

/// Append one data block (CAT, LEN, then every record) to `out`. Fails, appending nothing, if a
/// record fails or the block would exceed 65535 octets. An empty span gives a 3-octet block.
template <AsterixRecord R>
std::optional<EncodeError> encode_block(std::span<const R> records, std::vector<std::uint8_t>& out) {
  const std::size_t start = detail::begin_block(R::kCategory, out);
  for (const R& r : records) {
    if (auto e = encode_record(r, out)) {
      out.resize(start);
      return e;
    }
  }
  return detail::end_block(R::kCategory, start, out);
}

}  // namespace radreg::asterix
