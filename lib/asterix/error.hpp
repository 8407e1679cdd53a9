// Errors reported by the ASTERIX decoder, encoder and recording parsers. Nothing in
// lib/asterix throws for bad input: every problem is returned as one of these values.
#pragma once

#include <cstddef>
#include <string>

namespace radreg::asterix {

/// Why some input bytes were rejected.
struct DecodeError {
  /// Byte offset, from the start of the buffer given to the decoder/parser, of the first byte
  /// that could not be accepted (e.g. the item whose length runs past the end of the block).
  std::size_t offset = 0;
  /// ASTERIX category of the data block concerned; -1 when unknown (block header unreadable,
  /// or an error in a recording container such as a pcap header).
  int category = -1;
  /// What was being read: "I048/040", "FSPEC", "block header", "pcap record header", ...
  std::string item;
  /// Human-readable reason.
  std::string message;

  /// "CAT048 I048/250 at byte 123: repetition count 7 runs past the end of the block".
  std::string to_string() const;

  bool operator==(const DecodeError&) const = default;
};

/// Why a value struct could not be encoded (a value outside what the item can represent).
struct EncodeError {
  std::string item;     ///< e.g. "I048/040"
  std::string message;  ///< e.g. "rho 300.0 NM outside [0, 256) NM"

  std::string to_string() const { return item + ": " + message; }
  bool operator==(const EncodeError&) const = default;
};

}  // namespace radreg::asterix
