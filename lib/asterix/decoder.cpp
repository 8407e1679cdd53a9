#include "asterix/decoder.hpp"

#include <string>

#include "asterix/uap.hpp"
#include "asterix/wire.hpp"

namespace radreg::asterix {

namespace {

using wire::Bytes;

const detail::Uap* uap_for(int category) {
  switch (category) {
    case 48: return &detail::cat048_uap();
    case 21: return &detail::cat021_uap();
    case 34: return &detail::cat034_uap();
    default: return nullptr;
  }
}

std::string frn_label(const detail::Uap& uap, int frn) {
  const char* n = frn <= uap.n_items ? uap.items[frn - 1].name : nullptr;
  return n ? std::string(n) : "FRN " + std::to_string(frn);
}

/// Decode one record of `Rec` starting at data[pos] (data ends at the end of the block).
/// On success advances pos and fills rec/items; on failure fills err (offsets absolute).
template <typename Rec>
bool decode_record(const detail::Uap& uap, Bytes data, std::size_t& pos, std::size_t abs_base,
                   Rec& rec, std::uint64_t& items, DecodeError& err) {
  const std::size_t start = pos;
  const int max_fspec = (uap.n_items + 6) / 7;
  err.category = uap.category;

  // FSPEC
  std::uint64_t bits = 0;
  int n_fspec = 0;
  for (;;) {
    if (pos >= data.size()) {
      err.offset = abs_base + pos;
      err.item = "FSPEC";
      err.message = "FSPEC runs past the end of the block";
      return false;
    }
    if (n_fspec == max_fspec) {
      err.offset = abs_base + pos;
      err.item = "FSPEC";
      err.message = "FSPEC longer than the UAP (" + std::to_string(max_fspec) + " octets)";
      return false;
    }
    const std::uint8_t o = data[pos++];
    for (int b = 7; b >= 1; --b) {
      if ((o >> b) & 1) bits |= std::uint64_t{1} << (n_fspec * 7 + (7 - b));
    }
    ++n_fspec;
    if ((o & 1) == 0) break;
  }
  if (bits == 0) {
    err.offset = abs_base + start;
    err.item = "FSPEC";
    err.message = "empty FSPEC (no item announced)";
    return false;
  }

  // Items, in FRN order.
  for (int frn = 1; frn <= 64; ++frn) {
    if (((bits >> (frn - 1)) & 1) == 0) continue;
    if (frn > uap.n_items || uap.items[frn - 1].rule == wire::Rule::kUndefined) {
      err.offset = abs_base + start;
      err.item = "FSPEC";
      err.message = "FSPEC announces " + frn_label(uap, frn) + ", which is not in the CAT" +
                    std::to_string(uap.category) + " UAP (spare)";
      return false;
    }
    const wire::ItemSpec& spec = uap.items[frn - 1];
    wire::RuleFailure why;
    auto len = wire::item_length(spec, data.subspan(pos), why);
    if (!len) {
      err.offset = abs_base + pos + why.offset;
      err.item = spec.name;
      err.message = why.message;
      return false;
    }
    std::string perr;
    if (!detail::parse_item(frn, data.subspan(pos, *len), rec, perr)) {
      err.offset = abs_base + pos;
      err.item = spec.name;
      err.message = perr;
      return false;
    }
    pos += *len;
  }
  items = bits;
  return true;
}

template <typename Rec>
void decode_block_records(const detail::Uap& uap, Bytes block, std::size_t abs_block,
                          std::size_t block_index, DecodeResult& out) {
  BlockInfo& info = out.blocks[block_index];
  std::size_t pos = 3;
  while (pos < block.size()) {
    DecodedRecord dr;
    dr.category = static_cast<std::uint8_t>(uap.category);
    dr.offset = abs_block + pos;
    dr.block_index = block_index;
    Rec rec;
    DecodeError err;
    const std::size_t start = pos;
    if (!decode_record(uap, block, pos, abs_block, rec, dr.items, err)) {
      out.errors.push_back(std::move(err));
      info.complete = false;
      return;
    }
    dr.length = pos - start;
    dr.value = std::move(rec);
    out.records.push_back(std::move(dr));
    ++info.records;
  }
  info.complete = true;
}

}  // namespace

bool is_supported_category(int category) { return uap_for(category) != nullptr; }

const char* uap_item_name(int category, int frn) {
  const detail::Uap* u = uap_for(category);
  if (!u || frn < 1 || frn > u->n_items) return nullptr;
  return u->items[frn - 1].name;
}

int uap_size(int category) {
  const detail::Uap* u = uap_for(category);
  return u ? u->n_items : 0;
}

void decode(std::span<const std::uint8_t> bytes, DecodeResult& out, std::size_t base) {
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t left = bytes.size() - pos;
    if (left < 3) {
      out.errors.push_back({base + pos, bytes[pos], "block header",
                            "only " + std::to_string(left) +
                                " octets left, a data block needs at least 3 (CAT, LEN)"});
      return;
    }
    const int cat = bytes[pos];
    const std::size_t len = wire::be16(bytes.data() + pos + 1);
    if (len < 3) {
      out.errors.push_back({base + pos + 1, cat, "LEN",
                            "LEN " + std::to_string(len) + " is smaller than the 3-octet header"});
      return;
    }
    if (len > left) {
      out.errors.push_back({base + pos + 1, cat, "LEN",
                            "LEN " + std::to_string(len) + " runs past the end of the buffer (" +
                                std::to_string(left) + " octets left)"});
      return;
    }
    BlockInfo info;
    info.category = static_cast<std::uint8_t>(cat);
    info.offset = base + pos;
    info.length = len;
    info.supported = is_supported_category(cat);
    info.complete = !info.supported;
    out.blocks.push_back(info);
    const std::size_t idx = out.blocks.size() - 1;
    const Bytes block = bytes.subspan(pos, len);
    switch (cat) {
      case 48: decode_block_records<cat048::Record>(detail::cat048_uap(), block, base + pos, idx, out); break;
      case 21: decode_block_records<cat021::Record>(detail::cat021_uap(), block, base + pos, idx, out); break;
      case 34: decode_block_records<cat034::Record>(detail::cat034_uap(), block, base + pos, idx, out); break;
      default: break;
    }
    pos += len;
  }
}

DecodeResult decode(std::span<const std::uint8_t> bytes) {
  DecodeResult r;
  decode(bytes, r, 0);
  return r;
}

}  // namespace radreg::asterix
