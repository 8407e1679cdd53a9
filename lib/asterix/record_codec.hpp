// Internal to lib/asterix (not part of the public API): the one record decoder and encoder,
// driven by a category's UAP (uap.hpp). Records are passed type-erased (void*): the UAP's codecs
// know the Record type they were built for, and the public templates (encoder.hpp,
// passthrough.hpp) pair each Record type with its category's UAP.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asterix/error.hpp"
#include "asterix/uap.hpp"
#include "asterix/wire.hpp"

namespace radreg::asterix::detail {

/// Where the items of a record lie, relative to the record's first octet (its FSPEC).
struct ItemExtents {
  std::array<std::uint16_t, 64> offset{};  ///< of FRN frn at [frn - 1], when present
  std::array<std::uint16_t, 64> length{};
  std::uint16_t fspec_length = 0;  ///< octets of the FSPEC (it may be longer than needed)
};

struct RecordResult {
  std::uint64_t items = 0;          ///< FSPEC bits, bit frn - 1
  std::uint64_t out_of_limits = 0;  ///< items with a value outside its limits
  const Uap* uap = nullptr;         ///< the UAP (variation) the record was decoded with
};

/// "CAT048".
std::string category_name(int category);

/// Decode one record starting at data[pos] (data ends where the block ends) into `record`, a
/// value-initialised Record of the UAP's category. On success advances pos past the record;
/// on failure fills `err` (offsets: abs_base + position in data).
bool decode_record(const Uap& uap, wire::Bytes data, std::size_t& pos, std::size_t abs_base, void* record,
                   RecordResult& result, DecodeError& err, ItemExtents* extents = nullptr);

/// Append the FSPEC and the present items of `record` (in the UAP variation it selects).
std::optional<EncodeError> encode_record(const Uap& uap, const void* record, std::vector<std::uint8_t>& out);

/// Append `original` (exactly one record, FSPEC and items, as received) with the items present
/// in `replace` encoded from it (replacing or adding them) and every other item copied octet
/// for octet. The FSPEC is the original's when the set of items is unchanged, else rebuilt
/// (minimal). `scratch`: a value-initialised Record of the category, to decode `original` into.
std::optional<EncodeError> reemit_record(const Uap& uap, wire::Bytes original, void* scratch,
                                         const void* replace, std::vector<std::uint8_t>& out);

}  // namespace radreg::asterix::detail
