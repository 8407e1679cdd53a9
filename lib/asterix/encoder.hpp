// ASTERIX encoder for the items of cat048.hpp, cat021.hpp and cat034.hpp (e.g. for a simulator
// emitting radar plots and ADS-B reports). Pure: bytes out, no I/O, no throw.
//
// Each present optional item is written in UAP order with the minimal FSPEC; quantities are
// rounded to the nearest LSB; extended items get only the extensions needed for their non-zero
// fields. decode(encode(x)) == x holds for every x whose values are exact LSB multiples within
// range, and within half an LSB otherwise (angles are wrapped into [0, 360)). A value the item
// cannot represent (out of range, not finite, too many bits) is an EncodeError and nothing is
// appended to the output.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "asterix/cat021.hpp"
#include "asterix/cat034.hpp"
#include "asterix/cat048.hpp"
#include "asterix/error.hpp"

namespace radreg::asterix {

/// Append one record (FSPEC + items) to `out`. A record with no item present is an error.
std::optional<EncodeError> encode_record(const cat048::Record& r, std::vector<std::uint8_t>& out);
std::optional<EncodeError> encode_record(const cat021::Record& r, std::vector<std::uint8_t>& out);
std::optional<EncodeError> encode_record(const cat034::Record& r, std::vector<std::uint8_t>& out);

/// Append one data block (CAT, LEN, then every record) to `out`. Fails, appending nothing, if a
/// record fails or the block would exceed 65535 octets. An empty span gives a 3-octet block.
std::optional<EncodeError> encode_block(std::span<const cat048::Record> records,
                                        std::vector<std::uint8_t>& out);
std::optional<EncodeError> encode_block(std::span<const cat021::Record> records,
                                        std::vector<std::uint8_t>& out);
std::optional<EncodeError> encode_block(std::span<const cat034::Record> records,
                                        std::vector<std::uint8_t>& out);

}  // namespace radreg::asterix
