#include "asterix/record_codec.hpp"

#include <algorithm>
#include <bit>

namespace radreg::asterix::detail {

namespace {

using wire::Bytes;

const Uap* const* all_uaps() {
  static const Uap* const all[] = {&kCat001Uap, &kCat002Uap, &kCat021Uap, &kCat034Uap, &kCat048Uap, &kCat062Uap,
                                   nullptr};
  return all;
}

std::string frn_label(const Uap& uap, int frn) {
  const char* n = frn <= static_cast<int>(uap.items.size()) ? uap.items[frn - 1].spec.name : nullptr;
  return n ? std::string(n) : "FRN " + std::to_string(frn);
}

/// Longest FSPEC of the category (over its UAP variations), in octets.
int max_fspec(const Uap& uap) {
  std::size_t n = uap.items.size();
  for (const Uap* v : uap.variations) n = std::max(n, v->items.size());
  return static_cast<int>((n + 6) / 7);
}

bool defined(const Uap& uap, int frn) {
  return frn <= static_cast<int>(uap.items.size()) && uap.items[frn - 1].spec.rule != wire::Rule::kUndefined;
}

/// Extent of a random field sequencing item at data[0]: N, then N x (FRN, item of that FRN).
std::optional<std::size_t> rfs_length(const Uap& uap, Bytes data, wire::RuleFailure& why) {
  if (data.empty()) {
    why = {0, "random field sequencing: no room for the field count"};
    return std::nullopt;
  }
  std::size_t pos = 1;
  for (int i = 0; i < data[0]; ++i) {
    if (pos >= data.size()) {
      why = {pos, "random field sequencing: field " + std::to_string(i + 1) + " runs past the end of the block"};
      return std::nullopt;
    }
    const int frn = data[pos];
    if (frn < 1 || !defined(uap, frn) || uap.items[frn - 1].spec.rule == wire::Rule::kRandomFieldSequencing) {
      why = {pos, "random field sequencing: FRN " + std::to_string(frn) + " cannot be sequenced"};
      return std::nullopt;
    }
    wire::RuleFailure inner;
    const auto n = wire::item_length(uap.items[frn - 1].spec, data.subspan(pos + 1), inner);
    if (!n) {
      why = {pos + 1 + inner.offset, "random field sequencing, " + frn_label(uap, frn) + ": " + inner.message};
      return std::nullopt;
    }
    pos += 1 + *n;
  }
  return pos;
}

/// The item of `u` whose codec is `c`, if any.
bool holds_codec(const Uap& u, const table::Codec* c) {
  return std::any_of(u.items.begin(), u.items.end(), [&](const UapItem& i) { return i.codec == c; });
}

/// An item `record` holds that is not in the variation `u` of `root`'s category.
std::optional<EncodeError> foreign_item(const Uap& root, const Uap& u, const void* record) {
  for (const Uap* v : root.variations) {
    for (const UapItem& i : v->items) {
      if (i.codec && i.codec->present(record) && !holds_codec(u, i.codec))
        return EncodeError{i.spec.name, "not in the " + category_name(root.category) + " " + u.variation + " UAP"};
    }
  }
  return std::nullopt;
}

/// The UAP variation `record` needs for encoding, or why it has none.
const Uap* encoding_uap(const Uap& root, const void* record, std::optional<EncodeError>& err) {
  if (!root.select) return &root;
  const Uap* u = root.select(record);
  if (!u) {
    // Without the selecting item, only the items common to every variation can be written (as
    // the decoder reads such a record, with the first variation).
    const std::span<const UapItem> common = root.items.first(static_cast<std::size_t>(root.select_after));
    for (const Uap* v : root.variations) {
      for (const UapItem& i : v->items) {
        const bool is_common =
            std::any_of(common.begin(), common.end(), [&](const UapItem& c) { return c.codec == i.codec; });
        if (i.codec && !is_common && i.codec->present(record)) {
          err = EncodeError{root.items[root.select_after - 1].spec.name, root.select_failure};
          return nullptr;
        }
      }
    }
    return &root;
  }
  err = foreign_item(root, *u, record);
  return err ? nullptr : u;
}

void append_fspec(std::uint64_t bits, std::vector<std::uint8_t>& out) {
  int top = 0;
  for (int f = 64; f >= 1; --f) {
    if ((bits >> (f - 1)) & 1) {
      top = f;
      break;
    }
  }
  const int n = (top + 6) / 7;
  for (int i = 0; i < n; ++i) {
    std::uint8_t o = 0;
    for (int k = 0; k < 7; ++k)
      if ((bits >> (i * 7 + k)) & 1) o |= static_cast<std::uint8_t>(1u << (7 - k));
    if (i + 1 < n) o |= 1;
    out.push_back(o);
  }
}

}  // namespace

const Uap* uap_for(int category) {
  for (const Uap* const* u = all_uaps(); *u; ++u)
    if ((*u)->category == category) return *u;
  return nullptr;
}

std::string category_name(int category) {
  std::string n = std::to_string(category);
  return "CAT" + std::string(n.size() < 3 ? 3 - n.size() : 0, '0') + n;
}

bool decode_record(const Uap& root, Bytes data, std::size_t& pos, std::size_t abs_base, void* record,
                   RecordResult& result, DecodeError& err, ItemExtents* extents) {
  const std::size_t start = pos;
  const int fspec_max = max_fspec(root);
  err.category = root.category;
  auto fail = [&](std::size_t at, std::string item, std::string message) {
    err.offset = abs_base + at;
    err.item = std::move(item);
    err.message = std::move(message);
    return false;
  };

  // FSPEC
  std::uint64_t bits = 0;
  for (int n = 0;; ++n) {
    if (pos >= data.size()) return fail(pos, "FSPEC", "FSPEC runs past the end of the block");
    if (n == fspec_max)
      return fail(pos, "FSPEC", "FSPEC longer than the UAP (" + std::to_string(fspec_max) + " octets)");
    const std::uint8_t o = data[pos++];
    for (int b = 7; b >= 1; --b)
      if ((o >> b) & 1) bits |= std::uint64_t{1} << (n * 7 + (7 - b));
    if ((o & 1) == 0) break;
  }
  if (bits == 0) return fail(start, "FSPEC", "empty FSPEC (no item announced)");
  if (extents) extents->fspec_length = static_cast<std::uint16_t>(pos - start);

  // Items, in FRN order; a UAP with variations is chosen once its common items are decoded.
  const Uap* uap = &root;
  bool chosen = !root.select;
  auto choose = [&]() {
    chosen = true;
    uap = root.select(record);
    return uap != nullptr;
  };
  result = RecordResult{};
  for (std::uint64_t left = bits; left; left &= left - 1) {
    const int frn = std::countr_zero(left) + 1;
    if (!chosen && frn > root.select_after && !choose())
      return fail(start, root.items[root.select_after - 1].spec.name, root.select_failure);
    if (!defined(*uap, frn))
      return fail(start, "FSPEC",
                  "FSPEC announces " + frn_label(*uap, frn) + ", which is not in the " + category_name(uap->category) +
                      (*uap->variation ? std::string(" ") + uap->variation : std::string()) + " UAP (spare)");
    const UapItem& item = uap->items[frn - 1];
    wire::RuleFailure why;
    const auto len = item.spec.rule == wire::Rule::kRandomFieldSequencing
                         ? rfs_length(*uap, data.subspan(pos), why)
                         : wire::item_length(item.spec, data.subspan(pos), why);
    if (!len) return fail(pos + why.offset, item.spec.name, why.message);
    if (item.codec && !item.codec->decode(data.subspan(pos, *len), record))
      result.out_of_limits |= std::uint64_t{1} << (frn - 1);
    if (extents) {
      extents->offset[frn - 1] = static_cast<std::uint16_t>(pos - start);
      extents->length[frn - 1] = static_cast<std::uint16_t>(*len);
    }
    pos += *len;
  }
  if (!chosen && !choose()) uap = &root;  // only common items: the first variation names them
  result.items = bits;
  result.uap = uap;
  return true;
}

std::optional<EncodeError> encode_record(const Uap& root, const void* record, std::vector<std::uint8_t>& out) {
  std::optional<EncodeError> err;
  const Uap* uap = encoding_uap(root, record, err);
  if (!uap) return err;
  std::vector<std::uint8_t> body;
  body.reserve(64);
  std::uint64_t bits = 0;
  for (std::size_t k = 0; k < uap->items.size(); ++k) {
    const UapItem& item = uap->items[k];
    if (!item.codec || !item.codec->present(record)) continue;
    if (auto e = item.codec->encode(record, item.spec, body)) return e;
    bits |= std::uint64_t{1} << k;
  }
  if (bits == 0) return EncodeError{category_name(root.category), "record has no item to encode"};
  append_fspec(bits, out);
  out.insert(out.end(), body.begin(), body.end());
  return std::nullopt;
}

std::optional<EncodeError> reemit_record(const Uap& root, Bytes original, void* scratch, const void* replace,
                                         std::vector<std::uint8_t>& out) {
  const std::string cat = category_name(root.category);
  std::size_t pos = 0;
  RecordResult got;
  DecodeError derr;
  ItemExtents ext;
  if (!decode_record(root, original, pos, 0, scratch, got, derr, &ext))
    return EncodeError{cat, "original record: " + derr.to_string()};
  if (pos != original.size())
    return EncodeError{cat, "original: " + std::to_string(original.size()) + " octets hold more than one record"};
  const Uap* uap = got.uap;
  if (root.select) {
    // The replacement may leave out I001/020 (the original's variation stays) but not change it.
    const Uap* wanted = root.select(replace);
    if (wanted && wanted != uap) return EncodeError{cat, "the replacement changes the record's UAP variation"};
    if (auto e = foreign_item(root, *uap, replace)) return e;
  }
  std::vector<std::uint8_t> body;
  body.reserve(original.size() + 16);
  std::uint64_t bits = 0;
  for (std::size_t k = 0; k < uap->items.size(); ++k) {
    const UapItem& item = uap->items[k];
    const std::uint64_t bit = std::uint64_t{1} << k;
    if (item.codec && item.codec->present(replace)) {
      if (auto e = item.codec->encode(replace, item.spec, body)) return e;
    } else if (got.items & bit) {
      const auto at = original.begin() + ext.offset[k];
      body.insert(body.end(), at, at + ext.length[k]);
    } else {
      continue;
    }
    bits |= bit;
  }
  if (bits == got.items) out.insert(out.end(), original.begin(), original.begin() + ext.fspec_length);
  else append_fspec(bits, out);
  out.insert(out.end(), body.begin(), body.end());
  return std::nullopt;
}

}  // namespace radreg::asterix::detail
