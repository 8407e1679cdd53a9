#include "asterix/encoder.hpp"

#include "asterix/uap.hpp"
#include "asterix/wire.hpp"

namespace radreg::asterix {

namespace {

template <typename Rec>
std::optional<EncodeError> encode_record_impl(const Rec& r, const char* cat_name,
                                              std::vector<std::uint8_t>& out) {
  std::vector<std::uint8_t> body;
  body.reserve(64);
  std::uint64_t bits = 0;
  if (auto e = detail::encode_items(r, body, bits)) return e;
  if (bits == 0) return EncodeError{cat_name, "record has no item to encode"};
  int top = 0;  // highest FRN present
  for (int f = 64; f >= 1; --f) {
    if ((bits >> (f - 1)) & 1) {
      top = f;
      break;
    }
  }
  const int n_fspec = (top + 6) / 7;
  for (int i = 0; i < n_fspec; ++i) {
    std::uint8_t o = 0;
    for (int k = 0; k < 7; ++k) {
      if ((bits >> (i * 7 + k)) & 1) o |= static_cast<std::uint8_t>(1u << (7 - k));
    }
    if (i + 1 < n_fspec) o |= 1;
    out.push_back(o);
  }
  out.insert(out.end(), body.begin(), body.end());
  return std::nullopt;
}

template <typename Rec>
std::optional<EncodeError> encode_block_impl(std::span<const Rec> recs, int cat,
                                             const char* cat_name,
                                             std::vector<std::uint8_t>& out) {
  const std::size_t start = out.size();
  out.push_back(static_cast<std::uint8_t>(cat));
  out.push_back(0);
  out.push_back(0);
  for (const Rec& r : recs) {
    if (auto e = encode_record_impl(r, cat_name, out)) {
      out.resize(start);
      return e;
    }
  }
  const std::size_t len = out.size() - start;
  if (len > 0xFFFF) {
    out.resize(start);
    return EncodeError{cat_name, "data block of " + std::to_string(len) +
                                     " octets exceeds the 65535-octet LEN limit"};
  }
  out[start + 1] = static_cast<std::uint8_t>(len >> 8);
  out[start + 2] = static_cast<std::uint8_t>(len);
  return std::nullopt;
}

}  // namespace

std::optional<EncodeError> encode_record(const cat048::Record& r, std::vector<std::uint8_t>& out) {
  return encode_record_impl(r, "CAT048", out);
}
std::optional<EncodeError> encode_record(const cat021::Record& r, std::vector<std::uint8_t>& out) {
  return encode_record_impl(r, "CAT021", out);
}
std::optional<EncodeError> encode_record(const cat034::Record& r, std::vector<std::uint8_t>& out) {
  return encode_record_impl(r, "CAT034", out);
}

std::optional<EncodeError> encode_block(std::span<const cat048::Record> recs,
                                        std::vector<std::uint8_t>& out) {
  return encode_block_impl(recs, 48, "CAT048", out);
}
std::optional<EncodeError> encode_block(std::span<const cat021::Record> recs,
                                        std::vector<std::uint8_t>& out) {
  return encode_block_impl(recs, 21, "CAT021", out);
}
std::optional<EncodeError> encode_block(std::span<const cat034::Record> recs,
                                        std::vector<std::uint8_t>& out) {
  return encode_block_impl(recs, 34, "CAT034", out);
}

}  // namespace radreg::asterix
