// Internal to lib/asterix (not part of the public API): ASTERIX items described once, as tables
// of elements, and the one routine that decodes and encodes any such table.
//
// An element is `width` bits of an item (or of a compound subfield, or of one repetition of a
// repetitive item) starting at bit `bit`, counted from the first bit of those octets (bit 0 is
// the most significant bit of octet 0, as the specifications draw them). Its raw value is
// unsigned or two's complement; its value is raw x lsb, in `unit`. Each element is kept in a
// member of the item's value type (or in the value itself for a one-element item). Spare bits
// and FX bits are not elements: decoding ignores them, encoding writes spares as 0 and sets the
// FX bits an extended item needs.
//
// Limits [min, max] are the specification's (zoranbosnjak/asterix-specs), in the element's unit;
// by default only the range the bits can represent. A decoded value outside them is kept and
// reported (DecodedRecord::out_of_limits); the encoder refuses it. Cyclic elements (angles)
// have no limits: the encoder wraps them into [0, 2^width x lsb).
//
// A table becomes a Codec (function pointers, type-erased over the record or compound struct it
// is bound to) through the templates at the end of this file; a UAP (uap.hpp) is a list of
// (length rule, codec) pairs. Everything here is constexpr data and stateless functions.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "asterix/error.hpp"
#include "asterix/wire.hpp"

namespace radreg::asterix::table {

using wire::Bytes;

inline constexpr double kUnbounded = std::numeric_limits<double>::quiet_NaN();

enum class Coding : std::uint8_t {
  kUnsigned,  ///< raw binary
  kSigned,    ///< two's complement
  kCyclic,    ///< unsigned and periodic (azimuths, headings): wrapped when encoding
};

/// Specification limits of an element's value, in its unit. NaN: no limit beyond the bits.
struct Limits {
  double min = kUnbounded;
  double max = kUnbounded;
  bool max_open = false;  ///< "< max" rather than "<= max"
};
constexpr Limits at_most(double max) { return {kUnbounded, max, false}; }
constexpr Limits below(double max) { return {kUnbounded, max, true}; }
constexpr Limits within(double min, double max) { return {min, max, false}; }
constexpr Limits within_open(double min, double max) { return {min, max, true}; }

/// The element is the item's value itself (the record member is std::optional<double>,
/// std::optional<std::uint16_t>, ...).
struct Self {};

namespace impl {
template <class T, bool = std::is_class_v<T>>
struct MemberOf {
  using type = std::variant<Self>;
};
template <class T>
struct MemberOf<T, true> {
  using type = std::variant<Self, double T::*, bool T::*, std::uint8_t T::*, std::uint16_t T::*,
                            std::uint32_t T::*, int T::*>;
};
}  // namespace impl

/// Where an element is kept in the value type T.
template <class T>
using Member = typename impl::MemberOf<T>::type;

template <class T>
struct Element {
  const char* name = nullptr;  ///< as in the specification ("RHO"); "VALUE" when the item has one
  std::uint8_t bit = 0;        ///< first bit, from the start of the octets (0 = MSB of octet 0)
  std::uint8_t width = 0;      ///< bits, 1 to 32
  Coding coding = Coding::kUnsigned;
  double lsb = 1.0;            ///< value of one raw unit in `unit` (1 for codes, counts, flags)
  const char* unit = "";       ///< "NM", "deg", "s", "FL", "ft", "m/s", ...; "" for integers
  Limits limits{};
  Member<T> member{};
};

// Builders, so that a table reads like the specification's bit layout.
/// A one-bit flag.
template <class T>
constexpr Element<T> flag(const char* name, int bit, Member<T> m) {
  return {name, static_cast<std::uint8_t>(bit), 1, Coding::kUnsigned, 1.0, "", {}, m};
}
/// An unsigned integer: an enumeration, a code, a count or an identifier, kept raw.
template <class T>
constexpr Element<T> bits(const char* name, int bit, int width, Member<T> m) {
  return {name, static_cast<std::uint8_t>(bit), static_cast<std::uint8_t>(width), Coding::kUnsigned,
          1.0, "", {}, m};
}
/// A quantity: raw x lsb in `unit`.
template <class T>
constexpr Element<T> quantity(const char* name, int bit, int width, Coding coding, double lsb,
                              const char* unit, Member<T> m, Limits limits = {}) {
  return {name, static_cast<std::uint8_t>(bit), static_cast<std::uint8_t>(width), coding, lsb,
          unit, limits, m};
}

// ---- values --------------------------------------------------------------------------------

template <class T>
double get(const T& v, const Member<T>& m) {
  return std::visit(
      [&](auto p) -> double {
        if constexpr (std::is_same_v<decltype(p), Self>) {
          if constexpr (std::is_arithmetic_v<T>) return static_cast<double>(v);
          else return 0.0;
        } else {
          return static_cast<double>(v.*p);
        }
      },
      m);
}

template <class T>
void set(T& v, const Member<T>& m, double x) {
  std::visit(
      [&](auto p) {
        if constexpr (std::is_same_v<decltype(p), Self>) {
          if constexpr (std::is_arithmetic_v<T>) v = static_cast<T>(x);
        } else {
          using M = std::remove_reference_t<decltype(v.*p)>;
          if constexpr (std::is_same_v<M, bool>) v.*p = x != 0.0;
          else v.*p = static_cast<M>(x);
        }
      },
      m);
}

/// The raw bits [bit, bit + width) of p, big-endian (width <= 32).
inline std::uint64_t extract_bits(const std::uint8_t* p, unsigned bit, unsigned width) {
  const unsigned first = bit / 8, last = (bit + width - 1) / 8;
  std::uint64_t v = 0;
  for (unsigned i = first; i <= last; ++i) v = (v << 8) | p[i];
  const unsigned right = (last + 1) * 8 - (bit + width);
  return (v >> right) & ((std::uint64_t{1} << width) - 1);
}
/// ORs raw (its low `width` bits) into bits [bit, bit + width) of p.
void insert_bits(std::uint8_t* p, unsigned bit, unsigned width, std::uint64_t raw);

/// How an element's value is checked and turned into raw bits (non-template part).
struct Scalar {
  const char* name;
  unsigned width;
  Coding coding;
  double lsb;
  const char* unit;
  Limits limits;
};
inline double to_value(const Scalar& s, std::uint64_t raw) {
  const double x = s.coding == Coding::kSigned
                       ? static_cast<double>(wire::sign_extend(static_cast<std::uint32_t>(raw), static_cast<int>(s.width)))
                       : static_cast<double>(raw);
  return x * s.lsb;
}
inline bool within_limits(const Scalar& s, double v) {
  const Limits& l = s.limits;
  if (!std::isnan(l.min) && v < l.min) return false;
  if (!std::isnan(l.max) && (l.max_open ? v >= l.max : v > l.max)) return false;
  return true;
}
/// Raw bits of `value`, or the reason it cannot be encoded (appended to `why`).
std::optional<std::uint64_t> to_raw(const Scalar& s, double value, std::string& why);

template <class T>
constexpr Scalar scalar_of(const Element<T>& e) {
  return {e.name, e.width, e.coding, e.lsb, e.unit, e.limits};
}

/// Number of octets the elements span (the highest bit used, rounded up).
template <class T>
constexpr std::size_t octets_spanned(std::span<const Element<T>> elements) {
  std::size_t n = 0;
  for (const auto& e : elements) n = std::max<std::size_t>(n, (std::size_t{e.bit} + e.width + 7) / 8);
  return n;
}

// ---- the routine: elements <-> octets ---------------------------------------------------------

/// Decode the elements of `octets` into `v`. Elements lying past the end of `octets` (in the
/// absent extensions of an extended item) keep their value in `v`. False if a value lies outside
/// its limits.
template <class T>
bool read_elements(std::span<const Element<T>> elements, Bytes octets, T& v) {
  bool ok = true;
  for (const auto& e : elements) {
    if (std::size_t{e.bit} + e.width > octets.size() * 8) continue;
    const Scalar s = scalar_of(e);
    const double x = to_value(s, extract_bits(octets.data(), e.bit, e.width));
    set(v, e.member, x);
    ok = within_limits(s, x) && ok;
  }
  return ok;
}

/// Encode the elements of `v` into `n` zeroed octets at `p` (elements past them must be 0).
template <class T>
std::optional<EncodeError> write_elements(std::span<const Element<T>> elements, const T& v,
                                          const char* item, std::uint8_t* p, std::size_t n) {
  for (const auto& e : elements) {
    const double x = get(v, e.member);
    std::string why;
    const auto raw = to_raw(scalar_of(e), x, why);
    if (!raw) return EncodeError{item, why};
    if (std::size_t{e.bit} + e.width > n * 8) {
      if (*raw != 0) return EncodeError{item, std::string(e.name) + " does not fit in the item"};
      continue;
    }
    insert_bits(p, e.bit, e.width, *raw);
  }
  return std::nullopt;
}

/// Octets of an FX-extended item (parts of `part` octets, FX in the last bit of each) that `v`
/// needs: the parts up to the last one holding a non-zero element, at least one.
template <class T>
std::size_t extended_octets(std::span<const Element<T>> elements, const T& v, std::size_t part) {
  std::size_t parts = 1;
  for (const auto& e : elements) {
    if (get(v, e.member) == 0.0) continue;
    parts = std::max(parts, (std::size_t{e.bit} + e.width - 1) / (8 * part) + 1);
  }
  return parts * part;
}

/// Set the FX bit of every part but the last of an extended item of `n` octets.
void set_fx_bits(std::uint8_t* p, std::size_t n, std::size_t part);

/// Encode `v` as the item `spec` (fixed: spec.size octets; extended: spec.size octets per part).
template <class T>
std::optional<EncodeError> encode_elements(std::span<const Element<T>> elements, const T& v,
                                           const wire::ItemSpec& spec,
                                           std::vector<std::uint8_t>& out) {
  const std::size_t part = spec.size ? spec.size : 1;
  const std::size_t n = spec.rule == wire::Rule::kExtended ? extended_octets(elements, v, part)
                                                           : spec.size;
  const std::size_t start = out.size();
  out.resize(start + n, 0);
  if (auto e = write_elements(elements, v, spec.name, out.data() + start, n)) {
    out.resize(start);
    return e;
  }
  if (spec.rule == wire::Rule::kExtended) set_fx_bits(out.data() + start, n, part);
  return std::nullopt;
}

// ---- codecs: a table bound to its place in a record -----------------------------------------

/// Receives decoded values by element name (element_values() in decoder.hpp).
struct ElementVisitor {
  virtual ~ElementVisitor() = default;
  /// `name`: "RHO", or "SUB_RHO" for an element of compound subfield SUB; `index`: repetition.
  virtual void number(const std::string& name, std::size_t index, double value) = 0;
  virtual void text(const std::string& name, std::size_t index, const std::string& value) = 0;
};

/// How one item (or compound subfield) is read into, tested in and written from the value struct
/// it belongs to (a record, or a compound item's struct), passed as void*.
struct Codec {
  /// Decode exactly the item's octets (its extent already checked by its length rule) into the
  /// struct. False: a value is outside its limits (it is kept).
  bool (*decode)(Bytes octets, void* owner);
  bool (*present)(const void* owner);
  /// Append the item's octets; on error nothing is appended.
  std::optional<EncodeError> (*encode)(const void* owner, const wire::ItemSpec& spec,
                                       std::vector<std::uint8_t>& out);
  void (*visit)(const void* owner, const std::string& prefix, ElementVisitor& v);
};

namespace impl {
template <class M>
struct MemberTraits;
template <class C, class V>
struct MemberTraits<std::optional<V> C::*> {
  using Owner = C;
  using Value = V;
};
template <class V>
struct VectorValue;
template <class E>
struct VectorValue<std::vector<E>> {
  using type = E;
};

template <class V>
void visit_elements(std::span<const Element<V>> elements, const V& v, const std::string& prefix,
                    std::size_t index, ElementVisitor& vis) {
  for (const auto& e : elements) vis.number(prefix + e.name, index, get(v, e.member));
}
}  // namespace impl

/// The parts every codec shares: the member `Member` (std::optional<V> Owner::*) it keeps its
/// value in, reached through the type-erased owner.
template <auto Member>
struct Bound {
  using Owner = typename impl::MemberTraits<decltype(Member)>::Owner;
  using Value = typename impl::MemberTraits<decltype(Member)>::Value;
  static const Value& value(const void* owner) { return *(static_cast<const Owner*>(owner)->*Member); }
  static void store(void* owner, Value v) { static_cast<Owner*>(owner)->*Member = std::move(v); }
  static bool present(const void* owner) { return (static_cast<const Owner*>(owner)->*Member).has_value(); }
};

/// Fixed or extended item (or subfield) described by `Elements`.
template <auto Member, const auto& Elements>
struct ElementsCodec : Bound<Member> {
  using B = Bound<Member>;
  static constexpr std::span<const Element<typename B::Value>> kElements{Elements};

  static bool decode(Bytes b, void* owner) {
    typename B::Value v{};
    const bool ok = read_elements(kElements, b, v);
    B::store(owner, v);
    return ok;
  }
  static std::optional<EncodeError> encode(const void* owner, const wire::ItemSpec& spec,
                                           std::vector<std::uint8_t>& out) {
    return encode_elements(kElements, B::value(owner), spec, out);
  }
  static void visit(const void* owner, const std::string& prefix, ElementVisitor& vis) {
    impl::visit_elements(kElements, B::value(owner), prefix, 0, vis);
  }
  static constexpr Codec kCodec{&decode, &B::present, &encode, &visit};
};

/// Repetitive item (std::optional<std::vector<E>> member): a repetition factor (1 octet), then
/// that many repetitions described by `Elements`. FxList: instead, parts described by
/// `Elements` chained by the FX bit ending each part ("repetitive fx"), at least one part.
template <auto Member, const auto& Elements, bool FxList>
struct ListCodec : Bound<Member> {
  using B = Bound<Member>;
  using List = typename B::Value;
  using E = typename impl::VectorValue<List>::type;
  static constexpr std::span<const Element<E>> kElements{Elements};
  static constexpr std::size_t kPart = octets_spanned(kElements);

  static bool decode(Bytes b, void* owner) {
    List list;
    bool ok = true;
    for (std::size_t pos = FxList ? 0 : 1; pos + kPart <= b.size(); pos += kPart) {
      E e{};
      ok = read_elements(kElements, b.subspan(pos, kPart), e) && ok;
      list.push_back(e);
    }
    B::store(owner, std::move(list));
    return ok;
  }
  static std::optional<EncodeError> encode(const void* owner, const wire::ItemSpec& spec,
                                           std::vector<std::uint8_t>& out) {
    const List& list = B::value(owner);
    if (FxList && list.empty()) return EncodeError{spec.name, "an FX-chained item needs at least one part"};
    if (!FxList && list.size() > 255) return EncodeError{spec.name, "more than 255 repetitions"};
    const std::size_t start = out.size();
    if (!FxList) out.push_back(static_cast<std::uint8_t>(list.size()));
    for (const E& e : list) {
      const std::size_t at = out.size();
      out.resize(at + kPart, 0);
      if (auto err = write_elements(kElements, e, spec.name, out.data() + at, kPart)) {
        out.resize(start);
        return err;
      }
    }
    if (FxList) set_fx_bits(out.data() + start, out.size() - start, kPart);
    return std::nullopt;
  }
  static void visit(const void* owner, const std::string& prefix, ElementVisitor& vis) {
    const List& list = B::value(owner);
    for (std::size_t i = 0; i < list.size(); ++i) impl::visit_elements(kElements, list[i], prefix, i, vis);
  }
  static constexpr Codec kCodec{&decode, &B::present, &encode, &visit};
};

/// Eight ICAO 6-bit characters (6 octets) in a std::optional<std::string> member, trailing
/// spaces cut (see wire::decode_icao_chars).
template <auto Member>
struct IcaoCharsCodec : Bound<Member> {
  using B = Bound<Member>;
  static bool decode(Bytes b, void* owner) {
    B::store(owner, wire::decode_icao_chars(b.data() + b.size() - 6));
    return true;
  }
  static std::optional<EncodeError> encode(const void* owner, const wire::ItemSpec& spec,
                                           std::vector<std::uint8_t>& out) {
    return wire::encode_icao_chars(B::value(owner), spec.name, out);
  }
  static void visit(const void* owner, const std::string& prefix, ElementVisitor& vis) {
    vis.text(prefix + "VALUE", 0, B::value(owner));
  }
  static constexpr Codec kCodec{&decode, &B::present, &encode, &visit};
};

/// One subfield of a compound item: its length rule and, when decoded, its codec (bound to a
/// member of the compound's struct).
struct Subfield {
  const char* name = nullptr;  ///< "PSR"; nullptr for a spare bit of the primary subfield
  wire::SubfieldSpec spec{};
  const Codec* codec = nullptr;  ///< nullptr: skipped (its extent only)
};

/// Decode, encode and visit a compound item's subfields (item_table.cpp).
bool decode_compound(std::span<const Subfield> subfields, const char* item, Bytes b, void* value);
std::optional<EncodeError> encode_compound(std::span<const Subfield> subfields, const void* value,
                                           const char* item, std::vector<std::uint8_t>& out);
void visit_compound(std::span<const Subfield> subfields, const void* value, const std::string& prefix,
                    ElementVisitor& vis);

/// Compound item whose subfields are `Subfields`, kept in a struct holding one member per
/// decoded subfield.
template <auto Member, const auto& Subfields>
struct CompoundCodec : Bound<Member> {
  using B = Bound<Member>;
  static constexpr std::span<const Subfield> kSubfields{Subfields};
  static constexpr auto kRules = [] {
    std::array<wire::SubfieldSpec, std::size(Subfields)> a{};
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = Subfields[i].spec;
    return a;
  }();

  static bool decode(Bytes b, void* owner) {
    typename B::Value v{};
    const bool ok = decode_compound(kSubfields, "", b, &v);
    B::store(owner, std::move(v));
    return ok;
  }
  static std::optional<EncodeError> encode(const void* owner, const wire::ItemSpec& spec,
                                           std::vector<std::uint8_t>& out) {
    return encode_compound(kSubfields, &B::value(owner), spec.name, out);
  }
  static void visit(const void* owner, const std::string& prefix, ElementVisitor& vis) {
    visit_compound(kSubfields, &B::value(owner), prefix, vis);
  }
  static constexpr Codec kCodec{&decode, &B::present, &encode, &visit};
};

// ---- subfield rows ---------------------------------------------------------------------------

template <auto Member, const auto& Elements>
constexpr Subfield sub(const char* name, std::uint8_t size) {
  return {name, {wire::Rule::kFixed, size}, &ElementsCodec<Member, Elements>::kCodec};
}
template <auto Member>
constexpr Subfield sub_chars(const char* name) {
  return {name, {wire::Rule::kFixed, 6}, &IcaoCharsCodec<Member>::kCodec};
}
/// A subfield whose extent is known but whose content is not decoded.
constexpr Subfield skip(const char* name, wire::Rule rule, std::uint8_t size) {
  return {name, {rule, size}, nullptr};
}
constexpr Subfield skip(const char* name, std::uint8_t fixed_size) {
  return skip(name, wire::Rule::kFixed, fixed_size);
}
/// A spare bit of the primary subfield (its subfield is undefined).
constexpr Subfield spare_subfield() { return {}; }

}  // namespace radreg::asterix::table
