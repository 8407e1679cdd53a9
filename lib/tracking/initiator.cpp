#include "tracking/initiator.hpp"

#include <bit>
#include <stdexcept>

namespace radreg {

void HitHistory::record(bool hit) {
  bits = (bits << 1) | (hit ? 1u : 0u);
  ++opportunities;
  if (hit) {
    ++hits;
    consecutive_misses = 0;
  } else {
    ++consecutive_misses;
  }
}

int HitHistory::hits_in_last(int n) const {
  if (n <= 0) return 0;
  const std::uint32_t mask = n >= 32 ? ~0u : ((1u << n) - 1u);
  return std::popcount(bits & mask);
}

MofNInitiator::MofNInitiator(MofNConfig cfg) : cfg_(cfg) {
  if (cfg_.m < 1 || cfg_.m > cfg_.n || cfg_.n > 32)
    throw std::invalid_argument("MofNInitiator: need 1 <= m <= n <= 32");
}

bool MofNInitiator::confirms(const HitHistory& h) const { return h.hits_in_last(cfg_.n) >= cfg_.m; }

bool MofNInitiator::fails(const HitHistory& h) const { return h.misses() > cfg_.n - cfg_.m; }

}  // namespace radreg
