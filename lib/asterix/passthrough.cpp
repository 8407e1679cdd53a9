#include "asterix/passthrough.hpp"

#include "asterix/record_codec.hpp"

namespace radreg::asterix {

std::span<const std::uint8_t> record_octets(std::span<const std::uint8_t> buffer, const DecodedRecord& d,
                                            std::size_t base_offset) {
  if (d.offset < base_offset || d.offset - base_offset + d.length > buffer.size()) return {};
  return buffer.subspan(d.offset - base_offset, d.length);
}

RawRecord raw_record(std::span<const std::uint8_t> buffer, const DecodedRecord& d, std::size_t base_offset) {
  const auto o = record_octets(buffer, d, base_offset);
  return RawRecord{d.category, std::vector<std::uint8_t>(o.begin(), o.end())};
}

namespace detail {
std::optional<EncodeError> reemit(int category, std::span<const std::uint8_t> original, void* scratch,
                                  const void* replace, std::vector<std::uint8_t>& out) {
  const Uap* uap = uap_for(category);
  if (!uap) return EncodeError{category_name(category), "category not supported"};
  return reemit_record(*uap, original, scratch, replace, out);
}
}  // namespace detail

std::optional<EncodeError> encode_corrected_plot(std::span<const std::uint8_t> original,
                                                 const cat048::PlotCorrection& c, std::vector<std::uint8_t>& out) {
  cat048::Record replace;
  replace.polar = c.polar;
  replace.track_number = c.track_number;
  replace.aircraft_address = c.aircraft_address;
  replace.aircraft_id = c.aircraft_id;
  return reemit(original, replace, out);
}

}  // namespace radreg::asterix
