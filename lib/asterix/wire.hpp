// Internal to lib/asterix (not part of the public API): bounded big-endian byte access, the
// ASTERIX length rules (fixed, extended/FX, repetitive, explicit, compound), the 6-bit ICAO
// character set, and quantisation helpers for the encoders. Callers of the library should use
// decoder.hpp / encoder.hpp instead.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "asterix/error.hpp"

namespace radreg::asterix::wire {

using Bytes = std::span<const std::uint8_t>;

inline std::uint32_t be16(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 8) | p[1];
}
inline std::uint32_t be24(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
}
inline std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}
inline std::uint32_t le16(const std::uint8_t* p) { return (std::uint32_t{p[1]} << 8) | p[0]; }
inline std::uint32_t le32(const std::uint8_t* p) {
  return (std::uint32_t{p[3]} << 24) | (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[1]} << 8) |
         p[0];
}

/// Two's complement value of the low `bits` bits of v (1 <= bits <= 32).
inline std::int32_t sign_extend(std::uint32_t v, int bits) {
  const std::uint64_t m = std::uint64_t{1} << (bits - 1);
  const std::uint64_t x = v & ((m << 1) - 1);
  return static_cast<std::int32_t>(static_cast<std::int64_t>(x ^ m) - static_cast<std::int64_t>(m));
}

inline void put8(std::vector<std::uint8_t>& o, std::uint32_t v) {
  o.push_back(static_cast<std::uint8_t>(v));
}
inline void put16(std::vector<std::uint8_t>& o, std::uint32_t v) {
  put8(o, v >> 8);
  put8(o, v);
}
inline void put24(std::vector<std::uint8_t>& o, std::uint32_t v) {
  put8(o, v >> 16);
  put16(o, v);
}
inline void put32(std::vector<std::uint8_t>& o, std::uint32_t v) {
  put16(o, v >> 16);
  put16(o, v);
}

// ---- length rules -------------------------------------------------------------------------

enum class Rule : std::uint8_t {
  kUndefined,   ///< spare / not in the UAP: its length cannot be known
  kFixed,       ///< `size` octets
  kExtended,    ///< parts of `size` octets (0 or 1: one) chained by the FX bit ending each part
  kRepetitive,  ///< 1-octet repetition factor REP, then REP x `size` octets
  kExplicit,    ///< 1-octet length (counting itself), then the rest (RE and SP fields)
  kCompound,    ///< FX-chained primary subfield, then the present subfields in order
  /// Random field sequencing (CAT001/CAT002 "RFS"): a count N, then N times an FRN octet and
  /// that FRN's item. Its extent needs the UAP: the record decoder follows it, item_length()
  /// cannot.
  kRandomFieldSequencing,
};

struct SubfieldSpec {
  Rule rule = Rule::kUndefined;
  std::uint8_t size = 0;
};

struct ItemSpec {
  const char* name = nullptr;  ///< "I048/040"; nullptr for an undefined FRN
  Rule rule = Rule::kUndefined;
  std::uint8_t size = 0;
  const SubfieldSpec* subfields = nullptr;  ///< compound only: subfields in primary-bit order
  std::uint8_t n_subfields = 0;
};

/// Where reading failed: offset relative to the start of the examined span, and why.
struct RuleFailure {
  std::size_t offset = 0;
  std::string message;
};

/// Length in octets of an item starting at data[0] (data ends where the block ends), or the
/// reason it cannot be determined within `data`. Never reads outside `data`.
std::optional<std::size_t> item_length(const ItemSpec& spec, Bytes data, RuleFailure& why);

/// Number of octets of an FX-chained field (extended item or compound primary) at data[0], made
/// of parts of `part` octets whose last bit is the FX bit.
std::optional<std::size_t> fx_chain_length(Bytes data, std::size_t part = 1);

// ---- quantities ----------------------------------------------------------------------------

/// round(value / lsb) as a signed integer; nullopt if not finite or outside [lo, hi].
std::optional<std::int64_t> quantise(double value, double lsb, std::int64_t lo, std::int64_t hi);

/// round(wrap(value, period) / lsb) mod (period / lsb): for angles and times of day that wrap.
std::optional<std::uint32_t> quantise_wrapped(double value, double lsb, std::uint32_t modulus);

// ---- ICAO 6-bit characters (Annex 10, as used by I048/240, I021/170) -------------------------

/// Decode 8 six-bit characters from 6 octets. Characters outside the ICAO set (A-Z, 0-9,
/// space) become '#'. Trailing spaces are removed.
std::string decode_icao_chars(const std::uint8_t* six_octets);
/// Encode up to 8 characters (upper- or lower-case letters, digits, space; anything else is
/// written as code 0, which decodes back to '#'), space-padded, into 6 octets.
std::optional<EncodeError> encode_icao_chars(const std::string& s, const char* item,
                                             std::vector<std::uint8_t>& out);

}  // namespace radreg::asterix::wire
