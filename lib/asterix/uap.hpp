// Internal to lib/asterix (not part of the public API): the User Application Profiles of the
// supported categories and the per-item parse/serialise hooks the generic record decoder and
// encoder (decoder.cpp, encoder.cpp) drive.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asterix/cat021.hpp"
#include "asterix/cat034.hpp"
#include "asterix/cat048.hpp"
#include "asterix/error.hpp"
#include "asterix/wire.hpp"

namespace radreg::asterix::detail {

/// A UAP: items[frn - 1] describes field reference number frn.
struct Uap {
  int category = 0;
  const wire::ItemSpec* items = nullptr;
  int n_items = 0;
};

const Uap& cat048_uap();
const Uap& cat021_uap();
const Uap& cat034_uap();

/// Parse the octets of item `frn` (exactly the item, as delimited by its length rule) into rec.
/// Items the library does not decode are accepted and ignored. Returns false (with a reason) if
/// the octets are not acceptable for this item.
bool parse_item(int frn, wire::Bytes item, cat048::Record& rec, std::string& why);
bool parse_item(int frn, wire::Bytes item, cat021::Record& rec, std::string& why);
bool parse_item(int frn, wire::Bytes item, cat034::Record& rec, std::string& why);

/// Serialise every present item of rec in increasing FRN order, appending the octets to `body`
/// and setting bit (frn - 1) of `fspec_bits` for each. nullopt on success; on error `body` may
/// hold a partial record (the caller discards it).
std::optional<EncodeError> encode_items(const cat048::Record& rec, std::vector<std::uint8_t>& body,
                                        std::uint64_t& fspec_bits);
std::optional<EncodeError> encode_items(const cat021::Record& rec, std::vector<std::uint8_t>& body,
                                        std::uint64_t& fspec_bits);
std::optional<EncodeError> encode_items(const cat034::Record& rec, std::vector<std::uint8_t>& body,
                                        std::uint64_t& fspec_bits);

}  // namespace radreg::asterix::detail
