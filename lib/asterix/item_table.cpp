#include "asterix/item_table.hpp"

#include <charconv>

namespace radreg::asterix::table {

void insert_bits(std::uint8_t* p, unsigned bit, unsigned width, std::uint64_t raw) {
  const unsigned first = bit / 8, last = (bit + width - 1) / 8;
  const unsigned right = (last + 1) * 8 - (bit + width);
  std::uint64_t v = (raw & ((std::uint64_t{1} << width) - 1)) << right;
  for (unsigned i = last + 1; i-- > first;) {
    p[i] |= static_cast<std::uint8_t>(v & 0xFF);
    v >>= 8;
  }
}

void set_fx_bits(std::uint8_t* p, std::size_t n, std::size_t part) {
  for (std::size_t end = part; end < n; end += part) p[end - 1] |= 1;
}

namespace {

std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
  return std::string(buf, r.ptr);
}

std::string with_unit(double v, const char* unit) {
  return *unit ? number(v) + " " + unit : number(v);
}

struct RawRange {
  std::int64_t lo, hi;
};
RawRange raw_range(const Scalar& s) {
  if (s.coding == Coding::kSigned)
    return {-(std::int64_t{1} << (s.width - 1)), (std::int64_t{1} << (s.width - 1)) - 1};
  return {0, (std::int64_t{1} << s.width) - 1};
}

std::string limits_text(const Scalar& s) {
  const Limits& l = s.limits;
  const RawRange r = raw_range(s);
  const double lo = std::isnan(l.min) ? static_cast<double>(r.lo) * s.lsb : l.min;
  const double hi = std::isnan(l.max) ? static_cast<double>(r.hi) * s.lsb : l.max;
  return "[" + number(lo) + ", " + number(hi) + (l.max_open ? ")" : "]") + (*s.unit ? " " : "") + s.unit;
}

}  // namespace

std::optional<std::uint64_t> to_raw(const Scalar& s, double value, std::string& why) {
  if (!std::isfinite(value)) {
    why = std::string(s.name) + " is not finite";
    return std::nullopt;
  }
  const std::uint64_t mask = (std::uint64_t{1} << s.width) - 1;
  if (s.coding == Coding::kCyclic)
    return *wire::quantise_wrapped(value, s.lsb, static_cast<std::uint32_t>(mask + 1));
  const RawRange r = raw_range(s);
  const auto q = wire::quantise(value, s.lsb, r.lo, r.hi);
  if (!q) {
    why = std::string(s.name) + " " + with_unit(value, s.unit) +
          (*s.unit ? " outside " + limits_text(Scalar{s.name, s.width, s.coding, s.lsb, s.unit, {}})
                   : " does not fit in " + std::to_string(s.width) + " bits");
    return std::nullopt;
  }
  if (!within_limits(s, static_cast<double>(*q) * s.lsb)) {
    why = std::string(s.name) + " " + with_unit(value, s.unit) + " outside the specification's " +
          limits_text(s);
    return std::nullopt;
  }
  return static_cast<std::uint64_t>(*q) & mask;
}

// ---- compound items --------------------------------------------------------------------------

namespace {
/// Calls f(subfield, octets) for each subfield the primary of `b` announces, in order.
template <class F>
void each_subfield(std::span<const Subfield> subfields, const char* item, Bytes b, F f) {
  const std::size_t prim = *wire::fx_chain_length(b);
  std::size_t pos = prim;
  for (std::size_t oct = 0; oct < prim; ++oct) {
    for (int bit = 7; bit >= 1; --bit) {
      if (((b[oct] >> bit) & 1) == 0) continue;
      const Subfield& sf = subfields[oct * 7 + static_cast<std::size_t>(7 - bit)];
      wire::RuleFailure why;
      const std::size_t n = *wire::item_length({item, sf.spec.rule, sf.spec.size}, b.subspan(pos), why);
      f(sf, b.subspan(pos, n));
      pos += n;
    }
  }
}
}  // namespace

bool decode_compound(std::span<const Subfield> subfields, const char* item, Bytes b, void* value) {
  // The item's length rule has checked the primary subfield and every announced subfield.
  bool ok = true;
  each_subfield(subfields, item, b, [&](const Subfield& sf, Bytes octets) {
    if (sf.codec) ok = sf.codec->decode(octets, value) && ok;
  });
  return ok;
}

std::optional<EncodeError> encode_compound(std::span<const Subfield> subfields, const void* value,
                                           const char* item, std::vector<std::uint8_t>& out) {
  std::size_t last = 0;
  bool any = false;
  for (std::size_t k = 0; k < subfields.size(); ++k) {
    if (subfields[k].codec && subfields[k].codec->present(value)) {
      last = k;
      any = true;
    }
  }
  // A compound item with no subfield present is one empty primary octet.
  const std::size_t n_prim = any ? last / 7 + 1 : 1;
  const std::size_t start = out.size();
  out.resize(start + n_prim, 0);
  for (std::size_t k = 0; any && k <= last; ++k) {
    const Subfield& sf = subfields[k];
    if (!sf.codec || !sf.codec->present(value)) continue;
    out[start + k / 7] |= static_cast<std::uint8_t>(0x80u >> (k % 7));
    if (auto e = sf.codec->encode(value, {item, sf.spec.rule, sf.spec.size}, out)) {
      out.resize(start);
      return e;
    }
  }
  set_fx_bits(out.data() + start, n_prim, 1);
  return std::nullopt;
}

void visit_compound(std::span<const Subfield> subfields, const void* value, const std::string& prefix,
                    ElementVisitor& vis) {
  for (const Subfield& sf : subfields) {
    if (sf.codec && sf.codec->present(value)) sf.codec->visit(value, prefix + sf.name + "_", vis);
  }
}

}  // namespace radreg::asterix::table
