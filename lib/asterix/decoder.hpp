// ASTERIX decoder: bytes in, value records out. Pure: no I/O, no allocation beyond the output
// vectors, never throws for bad data, never reads outside the given span.
//
// Input: a buffer holding zero or more ASTERIX data blocks back to back (one UDP datagram, a raw
// .ast file, a single block). Each data block is CAT (1 octet), LEN (2 octets, big-endian, the
// whole block including these 3), then records. Each record is an FSPEC followed by the items it
// announces, in UAP order; every item's extent is found from its length rule (fixed, extended by
// FX bits, repetitive, explicit, compound), so items the library does not decode are skipped.
//
// Supported categories: 1 (cat001.hpp, plots and tracks), 2 (cat002.hpp), 21 (cat021.hpp, ed.
// 2.1+), 34 (cat034.hpp), 48 (cat048.hpp), 62 (cat062.hpp). Blocks of any other category are
// skipped whole (by LEN) and listed with supported = false. Every item is described once, as a
// table of elements (see common.hpp); the same tables serve the encoder (encoder.hpp).
//
// Limits: a value outside the specification's limits for its element (a latitude beyond 90 deg,
// a time of day of 86400 s or more, ...) is kept as decoded, and its item is flagged in
// DecodedRecord::out_of_limits; the encoder refuses such values.
//
// Errors: a malformed record stops the decoding of its block (records cannot be re-synchronised
// without lengths) but the block's earlier records are kept and decoding resumes at the next
// block. A malformed block header (fewer than 3 octets left, LEN < 3, LEN past the end of the
// buffer) stops the decoding of the buffer. Each problem is one DecodeError naming the item and
// the byte offset.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "asterix/cat001.hpp"
#include "asterix/cat002.hpp"
#include "asterix/cat021.hpp"
#include "asterix/cat034.hpp"
#include "asterix/cat048.hpp"
#include "asterix/cat062.hpp"
#include "asterix/error.hpp"

namespace radreg::asterix {

using RecordValue = std::variant<cat048::Record, cat021::Record, cat034::Record, cat001::Record,
                                 cat002::Record, cat062::Record>;

/// One decoded record and where it came from.
struct DecodedRecord {
  std::uint8_t category = 0;    ///< 1, 2, 21, 34, 48 or 62 (matches the variant alternative)
  std::size_t offset = 0;       ///< byte offset of the record (its FSPEC) in the buffer
  std::size_t length = 0;       ///< octets of the record, FSPEC included
  std::size_t block_index = 0;  ///< index into DecodeResult::blocks
  /// Every item the FSPEC announced, decoded or skipped: bit (frn - 1) set for FRN frn. See
  /// uap_item_name() for the item at each FRN.
  std::uint64_t items = 0;
  /// Items holding a value outside the specification's limits (bit frn - 1), kept as decoded.
  std::uint64_t out_of_limits = 0;
  /// The UAP variation the record was decoded with: CAT001 0 plot, 1 track (chosen by I001/020
  /// TYP); 0 for the other categories. See uap_item_name().
  std::uint8_t uap_variation = 0;
  RecordValue value;
};

/// One data block seen in the buffer.
struct BlockInfo {
  std::uint8_t category = 0;
  std::size_t offset = 0;   ///< byte offset of CAT in the buffer
  std::size_t length = 0;   ///< LEN
  bool supported = false;   ///< a supported category: its records were decoded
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

/// True for the categories whose records are decoded (1, 2, 21, 34, 48, 62).
bool is_supported_category(int category);

/// Name of the item at FRN `frn` (1-based) of a supported category's UAP, e.g. "I048/040" or
/// "I048/SP"; nullptr for a spare FRN, an FRN past the UAP, or an unsupported category.
/// `variation`: DecodedRecord::uap_variation (CAT001: 0 plot UAP, 1 track UAP).
const char* uap_item_name(int category, int frn, int variation = 0);

/// Number of FRNs in a supported category's UAP (28 for CAT048, 49 for CAT021, 14 for CAT034,
/// 21 and 22 for the CAT001 plot and track UAPs, 14 for CAT002, 35 for CAT062), 0 otherwise.
int uap_size(int category, int variation = 0);

/// One decoded element, named as in the specification (asterix-specs, as Wireshark shows it).
struct ElementValue {
  int frn = 0;
  std::string item;     ///< "I048/040"
  std::string element;  ///< "RHO"; "VALUE" for a one-element item; "SUB_RHO" in compound subfield SUB
  std::size_t index = 0;  ///< repetition, for repetitive items (0 otherwise)
  double number = 0.0;  ///< the value in the element's unit (raw for codes, counts and flags)
  std::optional<std::string> text;  ///< characters (callsigns), instead of a number
};

/// Every element radreg decodes in the items of `record`, in FRN order, as the tables say.
std::vector<ElementValue> element_values(const DecodedRecord& record);

}  // namespace radreg::asterix
