// ASTERIX decoder: bytes in, value records out. Pure: no I/O, no allocation beyond the output
// vectors, never throws for bad data, never reads outside the given span.
//
// Input: a buffer holding zero or more ASTERIX data blocks back to back (one UDP datagram, a raw
// .ast file, a single block). Each data block is CAT (1 octet), LEN (2 octets, big-endian, the
// whole block including these 3), then records. Each record is an FSPEC followed by the items it
// announces, in UAP order; every item's extent is found from its length rule (fixed, extended by
// FX bits, repetitive, explicit, compound), so items the library does not decode are skipped.
//
// Supported categories: 48 (cat048.hpp), 21 (cat021.hpp, ed. 2.1+), 34 (cat034.hpp). Blocks of
// any other category are skipped whole (by LEN) and listed with supported = false.
//
// Errors: a malformed record stops the decoding of its block (records cannot be re-synchronised
// without lengths) but the block's earlier records are kept and decoding resumes at the next
// block. A malformed block header (fewer than 3 octets left, LEN < 3, LEN past the end of the
// buffer) stops the decoding of the buffer. Each problem is one DecodeError naming the item and
// the byte offset.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "asterix/cat021.hpp"
#include "asterix/cat034.hpp"
#include "asterix/cat048.hpp"
#include "asterix/error.hpp"

namespace radreg::asterix {

using RecordValue = std::variant<cat048::Record, cat021::Record, cat034::Record>;

/// One decoded record and where it came from.
struct DecodedRecord {
  std::uint8_t category = 0;    ///< 48, 21 or 34 (matches the variant alternative)
  std::size_t offset = 0;       ///< byte offset of the record (its FSPEC) in the buffer
  std::size_t length = 0;       ///< octets of the record, FSPEC included
  std::size_t block_index = 0;  ///< index into DecodeResult::blocks
  /// Every item the FSPEC announced, decoded or skipped: bit (frn - 1) set for FRN frn. See
  /// uap_item_name() for the item at each FRN.
  std::uint64_t items = 0;
  RecordValue value;
};

/// One data block seen in the buffer.
struct BlockInfo {
  std::uint8_t category = 0;
  std::size_t offset = 0;   ///< byte offset of CAT in the buffer
  std::size_t length = 0;   ///< LEN
  bool supported = false;   ///< category 21, 34 or 48: its records were decoded
  std::size_t records = 0;  ///< records decoded from this block
  bool complete = false;    ///< false if an error stopped the decoding of this block
};

struct DecodeResult {
  std::vector<DecodedRecord> records;
  std::vector<BlockInfo> blocks;
  std::vector<DecodeError> errors;

  bool ok() const { return errors.empty(); }
  void clear() {
    records.clear();
    blocks.clear();
    errors.clear();
  }
};

/// Decode every data block in `bytes`, appending to `out` (not cleared first, so one result can
/// gather several datagrams). Offsets reported are `base_offset` + the offset within `bytes`.
void decode(std::span<const std::uint8_t> bytes, DecodeResult& out, std::size_t base_offset = 0);

/// Same, into a fresh result.
DecodeResult decode(std::span<const std::uint8_t> bytes);

/// True for the categories whose records are decoded (21, 34, 48).
bool is_supported_category(int category);

/// Name of the item at FRN `frn` (1-based) of a supported category's UAP, e.g. "I048/040" or
/// "I048/SP"; nullptr for a spare FRN, an FRN past the UAP, or an unsupported category.
const char* uap_item_name(int category, int frn);

/// Number of FRNs in a supported category's UAP (28 for CAT048, 49 for CAT021, 14 for CAT034), 0
/// otherwise.
int uap_size(int category);

}  // namespace radreg::asterix
