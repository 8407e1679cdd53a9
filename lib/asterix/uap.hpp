// Internal to lib/asterix (not part of the public API): the User Application Profile of each
// supported category, as a list of (length rule, codec) rows built from the item tables of
// item_table.hpp. The generic record decoder and encoder (record_codec.cpp) drive them.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "asterix/item_table.hpp"
#include "asterix/wire.hpp"

namespace radreg::asterix::detail {

/// One FRN of a UAP: the item's length rule and, when decoded, its codec (bound to a member of
/// the category's Record). nullptr codec: the item is skipped (and passed through raw).
struct UapItem {
  wire::ItemSpec spec{};
  const table::Codec* codec = nullptr;
};

/// A UAP: items[frn - 1] describes field reference number frn.
struct Uap {
  int category = 0;
  std::span<const UapItem> items{};
  /// UAP variations (CAT001: plot or track, chosen by I001/020 TYP). When set, once the items up
  /// to FRN `select_after` are decoded (they are the same in every variation), select() gives
  /// the UAP of the whole record from what was decoded so far (nullptr: it cannot be chosen,
  /// with `select_failure` as the reason). The encoder asks select() with the whole record.
  const Uap* (*select)(const void* record) = nullptr;
  int select_after = 0;
  const char* select_failure = "";
  /// Every variation (this one included when there are several), for the encoder's check that
  /// a record holds no item of another variation.
  std::span<const Uap* const> variations{};
  const char* variation = "";  ///< "plot", "track"; "" for a category with one UAP
  /// Index of this variation (DecodedRecord::uap_variation).
  std::uint8_t variation_index = 0;
};

/// The UAP of each category, defined with its item tables in catNNN.cpp. CAT001: the plot
/// variation (which selects the track one by I001/020 TYP), and the track variation.
extern const Uap kCat001Uap, kCat001TrackUap, kCat002Uap, kCat021Uap, kCat034Uap, kCat048Uap, kCat062Uap;

/// The UAP of a supported category (CAT001: the plot variation), or nullptr.
const Uap* uap_for(int category);

// ---- rows ------------------------------------------------------------------------------------

using wire::Rule;

/// Fixed item of `size` octets described by `Elements`, kept in `Member`.
template <auto Member, const auto& Elements>
constexpr UapItem fixed(const char* name, std::uint8_t size) {
  return {{name, Rule::kFixed, size}, &table::ElementsCodec<Member, Elements>::kCodec};
}
/// Extended item: parts of one octet chained by their FX bit.
template <auto Member, const auto& Elements>
constexpr UapItem extended(const char* name) {
  return {{name, Rule::kExtended, 1}, &table::ElementsCodec<Member, Elements>::kCodec};
}
/// Repetitive item: a repetition factor, then repetitions described by `Elements`.
template <auto Member, const auto& Elements>
constexpr UapItem repetitive(const char* name) {
  using C = table::ListCodec<Member, Elements, false>;
  return {{name, Rule::kRepetitive, static_cast<std::uint8_t>(C::kPart)}, &C::kCodec};
}
/// "Repetitive fx" item: parts described by `Elements` (FX in each part's last bit).
template <auto Member, const auto& Elements>
constexpr UapItem fx_list(const char* name) {
  using C = table::ListCodec<Member, Elements, true>;
  return {{name, Rule::kExtended, static_cast<std::uint8_t>(C::kPart)}, &C::kCodec};
}
/// Eight ICAO 6-bit characters (6 octets).
template <auto Member>
constexpr UapItem chars(const char* name) {
  return {{name, Rule::kFixed, 6}, &table::IcaoCharsCodec<Member>::kCodec};
}
/// Compound item whose subfields are `Subfields`.
template <auto Member, const auto& Subfields>
constexpr UapItem compound(const char* name) {
  using C = table::CompoundCodec<Member, Subfields>;
  return {{name, Rule::kCompound, 0, C::kRules.data(), static_cast<std::uint8_t>(C::kRules.size())},
          &C::kCodec};
}
/// An item radreg does not decode: its extent only.
constexpr UapItem skipped(const char* name, Rule rule, std::uint8_t size = 0) {
  return {{name, rule, size}, nullptr};
}
/// A compound item radreg does not decode.
constexpr UapItem skipped(const char* name, std::span<const wire::SubfieldSpec> subfields) {
  return {{name, Rule::kCompound, 0, subfields.data(), static_cast<std::uint8_t>(subfields.size())},
          nullptr};
}
/// A spare FRN.
constexpr UapItem spare_frn() { return {}; }

/// N subfields of the same rule and size (compound items of ages, for instance).
template <std::size_t N>
constexpr std::array<wire::SubfieldSpec, N> uniform_subfields(Rule rule, std::uint8_t size) {
  std::array<wire::SubfieldSpec, N> a{};
  for (auto& s : a) s = {rule, size};
  return a;
}

}  // namespace radreg::asterix::detail
