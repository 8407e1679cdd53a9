#include "tracking/deleter.hpp"

#include <cmath>
#include <stdexcept>

namespace radreg {

MissDeleter::MissDeleter(DeleterConfig cfg) : cfg_(cfg) {
  if (cfg_.max_consecutive_misses < 1)
    throw std::invalid_argument("MissDeleter: max_consecutive_misses >= 1");
}

bool MissDeleter::deletes(const HitHistory& h, const Cov6& P) const {
  if (h.consecutive_misses >= cfg_.max_consecutive_misses) return true;
  if (cfg_.max_position_sigma_m > 0.0) {
    const double s2 = P(0, 0) + P(1, 1) + P(2, 2);
    if (std::sqrt(s2) > cfg_.max_position_sigma_m) return true;
  }
  return false;
}

}  // namespace radreg
