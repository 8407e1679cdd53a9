#include "asterix/wire.hpp"

#include <limits>

namespace radreg::asterix {

std::string DecodeError::to_string() const {
  std::string s;
  if (category >= 0) {
    char buf[16];
    const int c = category & 0xFF;
    buf[0] = 'C';
    buf[1] = 'A';
    buf[2] = 'T';
    buf[3] = static_cast<char>('0' + c / 100);
    buf[4] = static_cast<char>('0' + (c / 10) % 10);
    buf[5] = static_cast<char>('0' + c % 10);
    buf[6] = ' ';
    buf[7] = '\0';
    s += buf;
  }
  s += item.empty() ? std::string("?") : item;
  s += " at byte " + std::to_string(offset) + ": " + message;
  return s;
}

namespace wire {

std::optional<std::size_t> fx_chain_length(Bytes data, std::size_t part) {
  for (std::size_t end = part; end <= data.size(); end += part) {
    if ((data[end - 1] & 0x01) == 0) return end;
  }
  return std::nullopt;
}

std::optional<std::size_t> item_length(const ItemSpec& spec, Bytes data, RuleFailure& why) {
  switch (spec.rule) {
    case Rule::kUndefined:
      why = {0, "item not defined in the UAP (length unknown)"};
      return std::nullopt;
    case Rule::kFixed:
      if (data.size() < spec.size) {
        why = {0, "fixed item of " + std::to_string(spec.size) + " octets, only " +
                      std::to_string(data.size()) + " left in the block"};
        return std::nullopt;
      }
      return spec.size;
    case Rule::kExtended: {
      auto n = fx_chain_length(data, spec.size ? spec.size : 1);
      if (!n) why = {0, "extended item: FX chain runs past the end of the block"};
      return n;
    }
    case Rule::kRepetitive: {
      if (data.empty()) {
        why = {0, "repetitive item: no room for the repetition factor"};
        return std::nullopt;
      }
      const std::size_t n = 1 + std::size_t{data[0]} * spec.size;
      if (n > data.size()) {
        why = {0, "repetition factor " + std::to_string(data[0]) + " x " +
                      std::to_string(spec.size) + " octets runs past the end of the block"};
        return std::nullopt;
      }
      return n;
    }
    case Rule::kExplicit: {
      if (data.empty()) {
        why = {0, "explicit item: no room for the length octet"};
        return std::nullopt;
      }
      const std::size_t n = data[0];
      if (n == 0) {
        why = {0, "explicit item: length octet is 0"};
        return std::nullopt;
      }
      if (n > data.size()) {
        why = {0, "explicit length " + std::to_string(n) + " runs past the end of the block"};
        return std::nullopt;
      }
      return n;
    }
    case Rule::kCompound: {
      auto prim = fx_chain_length(data);
      if (!prim) {
        why = {0, "compound item: primary subfield FX chain runs past the end of the block"};
        return std::nullopt;
      }
      std::size_t pos = *prim;
      for (std::size_t oct = 0; oct < *prim; ++oct) {
        for (int bit = 7; bit >= 1; --bit) {
          if (((data[oct] >> bit) & 1) == 0) continue;
          const std::size_t k = oct * 7 + static_cast<std::size_t>(7 - bit);
          const SubfieldSpec sf = k < spec.n_subfields ? spec.subfields[k] : SubfieldSpec{};
          ItemSpec sub{spec.name, sf.rule, sf.size, nullptr, 0};
          if (sf.rule == Rule::kUndefined) {
            why = {oct, "compound item: primary subfield announces undefined subfield #" +
                            std::to_string(k + 1)};
            return std::nullopt;
          }
          RuleFailure inner;
          auto n = item_length(sub, data.subspan(pos), inner);
          if (!n) {
            why = {pos + inner.offset,
                   "subfield #" + std::to_string(k + 1) + ": " + inner.message};
            return std::nullopt;
          }
          pos += *n;
        }
      }
      return pos;
    }
    case Rule::kRandomFieldSequencing:
      why = {0, "random field sequencing inside a compound item"};
      return std::nullopt;
  }
  why = {0, "bad rule"};
  return std::nullopt;
}

std::optional<std::int64_t> quantise(double value, double lsb, std::int64_t lo, std::int64_t hi) {
  if (!std::isfinite(value)) return std::nullopt;
  const double q = std::round(value / lsb);
  if (q < static_cast<double>(lo) || q > static_cast<double>(hi)) return std::nullopt;
  return static_cast<std::int64_t>(q);
}

std::optional<std::uint32_t> quantise_wrapped(double value, double lsb, std::uint32_t modulus) {
  if (!std::isfinite(value)) return std::nullopt;
  const double period = lsb * modulus;
  double w = std::fmod(value, period);
  if (w < 0) w += period;
  double q = std::round(w / lsb);
  if (q >= modulus) q -= modulus;
  if (q < 0) q = 0;
  return static_cast<std::uint32_t>(q);
}

namespace {
char icao_char(unsigned c) {
  if (c >= 1 && c <= 26) return static_cast<char>('A' + c - 1);
  if (c == 32) return ' ';
  if (c >= 48 && c <= 57) return static_cast<char>('0' + c - 48);
  return '#';
}
}  // namespace

std::string decode_icao_chars(const std::uint8_t* p) {
  const std::uint64_t v = (std::uint64_t{be24(p)} << 24) | be24(p + 3);
  std::string s(8, ' ');
  for (int i = 0; i < 8; ++i) s[i] = icao_char(static_cast<unsigned>((v >> (42 - 6 * i)) & 0x3F));
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::optional<EncodeError> encode_icao_chars(const std::string& s, const char* item,
                                             std::vector<std::uint8_t>& out) {
  if (s.size() > 8) return EncodeError{item, "more than 8 characters: '" + s + "'"};
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    const char ch = i < s.size() ? s[i] : ' ';
    unsigned c = 0;  // code 0 is outside the ICAO set and decodes as '#'
    if (ch >= 'A' && ch <= 'Z') c = static_cast<unsigned>(ch - 'A' + 1);
    else if (ch >= 'a' && ch <= 'z') c = static_cast<unsigned>(ch - 'a' + 1);
    else if (ch >= '0' && ch <= '9') c = static_cast<unsigned>(ch - '0' + 48);
    else if (ch == ' ') c = 32;
    v = (v << 6) | c;
  }
  put24(out, static_cast<std::uint32_t>(v >> 24));
  put24(out, static_cast<std::uint32_t>(v & 0xFFFFFF));
  return std::nullopt;
}

}  // namespace wire
}  // namespace radreg::asterix
