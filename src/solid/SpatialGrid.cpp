#include "blast/solid/SpatialGrid.h"

#include <blast/core/Error.h>

#include <algorithm>
#include <limits>

namespace blast::solid {

void SpatialGrid::build(std::span<const Box> boxes, double minimumCellSize) {
  if (boxes.size() >= std::numeric_limits<std::uint32_t>::max() / 4) {
    throw SolverError("contact grid: too many boxes");
  }
  boxes_.assign(boxes.begin(), boxes.end());
  entries_.clear();
  if (boxes_.empty()) {
    bucketStart_.clear();
    return;
  }

  originX_ = std::numeric_limits<double>::max();
  originY_ = std::numeric_limits<double>::max();
  extents_.clear();
  double largest = 0.0;
  for (const Box &box : boxes_) {
    if (!std::isfinite(box.xmin) || !std::isfinite(box.ymin) || !std::isfinite(box.xmax) ||
        !std::isfinite(box.ymax) || box.xmax < box.xmin || box.ymax < box.ymin) {
      throw SolverError("contact grid: a box is not finite (the solid state has diverged)");
    }
    extents_.push_back(std::max(box.xmax - box.xmin, box.ymax - box.ymin));
    largest = std::max(largest, extents_.back());
    originX_ = std::min(originX_, box.xmin);
    originY_ = std::min(originY_, box.ymin);
  }
  const auto median = extents_.begin() + static_cast<std::ptrdiff_t>(extents_.size() / 2);
  std::nth_element(extents_.begin(), median, extents_.end());
  const double extent = std::max(minimumCellSize, *median);
  // Zero-size boxes only (points): any positive cell works (the largest box, or 1).
  cellSize_ = extent > 0.0 ? extent : (largest > 0.0 ? largest : 1.0);
  inverseCellSize_ = 1.0 / cellSize_;
  // A few boxes far larger than the median (a stretched face) would each fill many cells: the
  // cell doubles until all entries together are at most `budget` per box, so memory stays O(N).
  constexpr double budget = 16.0;
  const auto entryCount = [&] {
    double count = 0.0; // in double: a huge box's cells could overflow an integer product
    for (const Box &box : boxes_) {
      const auto span = [&](double low, double high, double origin) {
        return static_cast<double>(cellIndex(high - origin) - cellIndex(low - origin) + 1);
      };
      count += span(box.xmin, box.xmax, originX_) * span(box.ymin, box.ymax, originY_);
    }
    return count;
  };
  double entries = entryCount();
  while (entries > budget * static_cast<double>(boxes_.size()) + 64.0) {
    cellSize_ *= 2.0;
    inverseCellSize_ = 1.0 / cellSize_;
    entries = entryCount();
  }
  constexpr std::uint32_t mostEntries = std::numeric_limits<std::uint32_t>::max() / 4; // CSR offsets
  if (entries >= static_cast<double>(mostEntries)) {
    throw SolverError("contact grid: too many boxes");
  }

  scratch_.clear();
  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    const Box &box = boxes_[b];
    const std::int64_t ix0 = cellIndex(box.xmin - originX_);
    const std::int64_t ix1 = cellIndex(box.xmax - originX_);
    const std::int64_t iy0 = cellIndex(box.ymin - originY_);
    const std::int64_t iy1 = cellIndex(box.ymax - originY_);
    for (std::int64_t ix = ix0; ix <= ix1; ++ix) {
      for (std::int64_t iy = iy0; iy <= iy1; ++iy) {
        scratch_.push_back(Entry{ix, iy, static_cast<std::uint32_t>(b)});
      }
    }
  }

  // Power-of-two table with about two buckets per entry keeps collisions rare.
  std::size_t buckets = 1;
  while (buckets < 2 * scratch_.size()) {
    buckets *= 2;
  }
  bucketMask_ = buckets - 1;

  // Counting sort of the entries by bucket (CSR).
  bucketStart_.assign(buckets + 1, 0);
  for (const Entry &entry : scratch_) {
    ++bucketStart_[bucketOf(entry.ix, entry.iy) + 1];
  }
  for (std::size_t k = 0; k < buckets; ++k) {
    bucketStart_[k + 1] += bucketStart_[k];
  }
  entries_.resize(scratch_.size());
  // bucketStart_[k] is used as the fill cursor of bucket k, then restored.
  for (const Entry &entry : scratch_) {
    entries_[bucketStart_[bucketOf(entry.ix, entry.iy)]++] = entry;
  }
  for (std::size_t k = buckets; k > 0; --k) {
    bucketStart_[k] = bucketStart_[k - 1];
  }
  bucketStart_[0] = 0;
}

} // namespace blast::solid
