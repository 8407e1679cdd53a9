// A read-only view of some of the matched pairs of a span — all of them, or those at a list of
// indices — so that estimators can work on a training part, a held-back part or a subsample
// without copying pairs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "types/pairs.hpp"

namespace radreg {

class PairSubset {
 public:
  /// All pairs of `all`.
  PairSubset(std::span<const MatchedPair> all) : all_(all) {}  // NOLINT: implicit on purpose
  PairSubset(const std::vector<MatchedPair>& all) : all_(all) {}  // NOLINT: implicit on purpose
  /// The pairs all[index[k]], k = 0..index.size()−1 (indices must be < all.size()). Both spans
  /// must outlive the view.
  PairSubset(std::span<const MatchedPair> all, std::span<const std::uint32_t> index)
      : all_(all), index_(index), indexed_(true) {}

  std::size_t size() const { return indexed_ ? index_.size() : all_.size(); }
  bool empty() const { return size() == 0; }
  const MatchedPair& operator[](std::size_t k) const { return indexed_ ? all_[index_[k]] : all_[k]; }
  /// Index of element k in the underlying span.
  std::size_t source_index(std::size_t k) const { return indexed_ ? index_[k] : k; }
  std::span<const MatchedPair> source() const { return all_; }

 private:
  std::span<const MatchedPair> all_;
  std::span<const std::uint32_t> index_;
  bool indexed_ = false;
};

}  // namespace radreg
