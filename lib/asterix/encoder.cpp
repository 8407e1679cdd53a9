#include "asterix/encoder.hpp"

#include "asterix/record_codec.hpp"

namespace radreg::asterix::detail {

std::optional<EncodeError> encode_record(int category, const void* record, std::vector<std::uint8_t>& out) {
  const Uap* uap = uap_for(category);
  if (!uap) return EncodeError{category_name(category), "category not supported"};
  return encode_record(*uap, record, out);
}

std::size_t begin_block(int category, std::vector<std::uint8_t>& out) {
  const std::size_t start = out.size();
  out.insert(out.end(), {static_cast<std::uint8_t>(category), 0, 0});
  return start;
}

std::optional<EncodeError> end_block(int category, std::size_t start, std::vector<std::uint8_t>& out) {
  const std::size_t len = out.size() - start;
  if (len > 0xFFFF) {
    out.resize(start);
    return EncodeError{category_name(category),
                       "data block of " + std::to_string(len) + " octets exceeds the 65535-octet LEN limit"};
  }
  out[start + 1] = static_cast<std::uint8_t>(len >> 8);
  out[start + 2] = static_cast<std::uint8_t>(len);
  return std::nullopt;
}

}  // namespace radreg::asterix::detail
