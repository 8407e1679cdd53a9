// libFuzzer target for lib/asterix: the datagram decoder (all categories) and the recording
// parsers (.pcap, .gps, .ast) on arbitrary bytes. Besides the sanitizers (ASan, UBSan) it checks
// invariants and aborts when one fails:
//   * every record, block and error offset lies inside the input;
//   * every decoded record re-encodes, and decoding that encoding gives the same value back
//     (a record made only of items the library skips has no value and must be refused; a
//     record with a value outside the specification's limits must be refused, naming one of
//     the items flagged);
//   * re-emitting a decoded record with nothing replaced (passthrough.hpp) gives its octets
//     back unchanged.
// Every category: CAT001 (plot and track UAPs), CAT002, CAT021, CAT034, CAT048, CAT062.
// Built and run by tests/fuzz/run-fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <type_traits>
#include <variant>
#include <vector>

#include "asterix/decoder.hpp"
#include "asterix/encoder.hpp"
#include "asterix/passthrough.hpp"
#include "asterix/recording.hpp"

using namespace radreg::asterix;

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "asterix_fuzz invariant violated: %s\n", what);
  std::abort();
}

bool names_a_flagged_item(const DecodedRecord& d, const EncodeError& e) {
  for (int frn = 1; frn <= 64; ++frn) {
    if (!((d.out_of_limits >> (frn - 1)) & 1)) continue;
    const char* n = uap_item_name(d.category, frn, d.uap_variation);
    if (n && e.item == n) return true;
  }
  return false;
}

void check_pass_through(std::span<const std::uint8_t> bytes, const DecodedRecord& d) {
  const auto original = record_octets(bytes, d);
  if (original.size() != d.length) fail("record octets outside the input");
  std::vector<std::uint8_t> out;
  std::optional<EncodeError> e;
  std::visit([&](const auto& rec) { e = reemit(original, std::decay_t<decltype(rec)>{}, out); }, d.value);
  if (e) fail("a decoded record cannot be passed through");
  if (!std::equal(out.begin(), out.end(), original.begin(), original.end())) fail("pass-through changed the record");
}

void check_round_trip(const DecodedRecord& d) {
  std::vector<std::uint8_t> enc = {d.category, 0, 0};
  std::optional<EncodeError> e;
  bool empty = false;  // only items the library skips: nothing to encode
  std::visit(
      [&](const auto& rec) {
        empty = rec == std::decay_t<decltype(rec)>{};
        e = encode_record(rec, enc);
      },
      d.value);
  if (empty) {
    if (!e || enc.size() != 3) fail("an empty record was encoded");
    return;
  }
  if (d.out_of_limits) {
    if (!e || !names_a_flagged_item(d, *e)) fail("a value outside its limits was encoded");
    return;
  }
  if (e) fail("a decoded record does not re-encode");
  if (enc.size() > 0xFFFF) fail("re-encoded record too large");
  enc[1] = static_cast<std::uint8_t>(enc.size() >> 8);
  enc[2] = static_cast<std::uint8_t>(enc.size());
  const DecodeResult back = decode(enc);
  if (!back.ok() || back.records.size() != 1) fail("re-encoded record does not decode");
  if (!(back.records[0].value == d.value)) fail("decode(encode(x)) != x");
}

void decode_and_check(std::span<const std::uint8_t> bytes) {
  const DecodeResult r = decode(bytes);
  for (const auto& e : r.errors) {
    if (e.offset > bytes.size()) fail("error offset outside the input");
    if (e.item.empty() || e.message.empty()) fail("error without item or message");
  }
  for (const auto& b : r.blocks) {
    if (b.offset + b.length > bytes.size()) fail("block outside the input");
  }
  for (const auto& d : r.records) {
    if (d.offset + d.length > bytes.size()) fail("record outside the input");
    if (d.items == 0) fail("record without items");
    check_round_trip(d);
    check_pass_through(bytes, d);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Copy into an exact-size heap buffer so ASan catches any read past the end.
  const std::vector<std::uint8_t> buf(data, data + size);
  const std::span<const std::uint8_t> in(buf);

  decode_and_check(in);

  const BlockRecording ast = parse_ast(in);
  for (const auto& b : ast.blocks) {
    if (b.offset + b.bytes.size() > size) fail(".ast block outside the input");
    decode_and_check(b.bytes);
  }
  const BlockRecording gps = parse_gps(in);
  for (const auto& b : gps.blocks) {
    if (b.offset + b.bytes.size() + kGpsTrailerSize > size) fail(".gps block outside the input");
  }
  const PcapCapture cap = parse_pcap(in);
  for (const auto& d : cap.datagrams) {
    if (d.payload_offset + d.payload.size() > size) fail("pcap payload outside the input");
    decode_and_check(d.payload);
  }
  return 0;
}
