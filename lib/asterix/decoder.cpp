#include "asterix/decoder.hpp"

#include <string>
#include <utility>

#include "asterix/record_codec.hpp"
#include "asterix/wire.hpp"

namespace radreg::asterix {

namespace {

using wire::Bytes;

/// Makes the Record of `category` the value of `v` (value-initialised); nullptr if unsupported.
template <std::size_t... I>
void* emplace_record(RecordValue& v, int category, std::index_sequence<I...>) {
  void* p = nullptr;
  (void)((std::variant_alternative_t<I, RecordValue>::kCategory == category
              ? (p = v.index() == I ? static_cast<void*>(&std::get<I>(v)) : &v.emplace<I>(), true)
              : false) ||
         ...);
  return p;
}

const void* record_of(const RecordValue& v) {
  return std::visit([](const auto& r) -> const void* { return &r; }, v);
}

void decode_block_records(const detail::Uap& uap, Bytes block, std::size_t abs_block, std::size_t block_index,
                          DecodeResult& out) {
  BlockInfo& info = out.blocks[block_index];
  std::size_t pos = 3;
  while (pos < block.size()) {
    DecodedRecord dr;
    dr.category = static_cast<std::uint8_t>(uap.category);
    dr.offset = abs_block + pos;
    dr.block_index = block_index;
    void* rec = emplace_record(dr.value, uap.category, std::make_index_sequence<std::variant_size_v<RecordValue>>{});
    DecodeError err;
    detail::RecordResult res;
    const std::size_t start = pos;
    if (!detail::decode_record(uap, block, pos, abs_block, rec, res, err)) {
      out.errors.push_back(std::move(err));
      info.complete = false;
      return;
    }
    dr.length = pos - start;
    dr.items = res.items;
    dr.out_of_limits = res.out_of_limits;
    dr.uap_variation = res.uap->variation_index;
    out.records.push_back(std::move(dr));
    ++info.records;
  }
  info.complete = true;
}

const detail::Uap* variation(int category, int index) {
  const detail::Uap* u = detail::uap_for(category);
  if (!u || index == 0) return u;
  return u->variations.size() > static_cast<std::size_t>(index) ? u->variations[index] : nullptr;
}

struct Collector final : table::ElementVisitor {
  std::vector<ElementValue>& out;
  int frn = 0;
  const char* item = "";
  explicit Collector(std::vector<ElementValue>& o) : out(o) {}
  void number(const std::string& name, std::size_t index, double value) override {
    out.push_back({frn, item, name, index, value, std::nullopt});
  }
  void text(const std::string& name, std::size_t index, const std::string& value) override {
    out.push_back({frn, item, name, index, 0.0, value});
  }
};

}  // namespace

bool is_supported_category(int category) { return detail::uap_for(category) != nullptr; }

const char* uap_item_name(int category, int frn, int variation_index) {
  const detail::Uap* u = variation(category, variation_index);
  if (!u || frn < 1 || frn > static_cast<int>(u->items.size())) return nullptr;
  return u->items[frn - 1].spec.name;
}

int uap_size(int category, int variation_index) {
  const detail::Uap* u = variation(category, variation_index);
  return u ? static_cast<int>(u->items.size()) : 0;
}

std::vector<ElementValue> element_values(const DecodedRecord& d) {
  std::vector<ElementValue> out;
  const detail::Uap* u = variation(d.category, d.uap_variation);
  if (!u) return out;
  const void* rec = record_of(d.value);
  Collector c(out);
  for (std::size_t k = 0; k < u->items.size(); ++k) {
    const detail::UapItem& item = u->items[k];
    if (!((d.items >> k) & 1) || !item.codec || !item.codec->present(rec)) continue;
    c.frn = static_cast<int>(k + 1);
    c.item = item.spec.name;
    item.codec->visit(rec, "", c);
  }
  return out;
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
    const detail::Uap* uap = detail::uap_for(cat);
    BlockInfo info;
    info.category = static_cast<std::uint8_t>(cat);
    info.offset = base + pos;
    info.length = len;
    info.supported = uap != nullptr;
    info.complete = !info.supported;
    out.blocks.push_back(info);
    if (uap) decode_block_records(*uap, bytes.subspan(pos, len), base + pos, out.blocks.size() - 1, out);
    pos += len;
  }
}

DecodeResult decode(std::span<const std::uint8_t> bytes) {
  DecodeResult r;
  decode(bytes, r, 0);
  return r;
}

}  // namespace radreg::asterix
