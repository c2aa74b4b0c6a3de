#pragma once
// Broad-phase binning for contact detection (Munjiza & Andrews' NBS idea, "no binary search"):
// axis-aligned boxes are binned into a uniform grid and a point query inspects a single cell.
// The cell is the median box extent: a typical box touches 2 x 2 cells and a larger one more,
// the cell doubling while the boxes would fill more than 16 cells each on average. (A cell of the
// largest extent, NBS's choice, made every query of a graded mesh scan the hundreds of small
// boxes sharing the far field's cells: 11 of the 12.7 ms of a search of Example 3's shattered
// block.) Cells are hashed into a table sized by the number of entries, so memory stays O(N)
// however far apart fragments fly. Building and querying are O(N); storage is reused between
// builds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace blast::solid {

struct Box {
  double xmin = 0.0;
  double ymin = 0.0;
  double xmax = 0.0;
  double ymax = 0.0;
  [[nodiscard]] bool contains(double x, double y) const {
    return x >= xmin && x <= xmax && y >= ymin && y <= ymax;
  }
};

class SpatialGrid {
public:
  // Bins `boxes` (closed boxes with finite coordinates; throws blast::SolverError otherwise).
  // The cell size is the median box extent (or `minimumCellSize` if that is larger), doubled
  // while the boxes would make more than 16 entries each (plus 64) in all.
  void build(std::span<const Box> boxes, double minimumCellSize = 0.0);

  // Calls visit(boxIndex) exactly once for every box that contains the point (x, y).
  template <class Visitor> void forEachBoxContaining(double x, double y, Visitor &&visit) const {
    if (bucketStart_.empty() || !std::isfinite(x) || !std::isfinite(y)) {
      return;
    }
    const std::int64_t ix = cellIndex(x - originX_);
    const std::int64_t iy = cellIndex(y - originY_);
    const std::size_t bucket = bucketOf(ix, iy);
    for (std::uint32_t e = bucketStart_[bucket]; e < bucketStart_[bucket + 1]; ++e) {
      const Entry &entry = entries_[e];
      if (entry.ix == ix && entry.iy == iy && boxes_[entry.box].contains(x, y)) {
        visit(static_cast<std::size_t>(entry.box));
      }
    }
  }

  [[nodiscard]] double cellSize() const { return cellSize_; }
  [[nodiscard]] std::size_t boxCount() const { return boxes_.size(); }
  [[nodiscard]] std::size_t entryCount() const { return entries_.size(); } // (box, cell) pairs

private:
  struct Entry {
    std::int64_t ix = 0;
    std::int64_t iy = 0;
    std::uint32_t box = 0;
  };

  [[nodiscard]] std::int64_t cellIndex(double offset) const {
    // Clamped so that absurd coordinates cannot overflow the integer cell index.
    constexpr double limit = 4.0e15;
    double cells = std::floor(offset * inverseCellSize_);
    cells = cells < -limit ? -limit : (cells > limit ? limit : cells);
    return static_cast<std::int64_t>(cells);
  }
  [[nodiscard]] std::size_t bucketOf(std::int64_t ix, std::int64_t iy) const {
    // Two large odd multipliers (Teschner et al. 2003, spatial hashing for collision detection).
    const auto h =
        static_cast<std::uint64_t>(ix) * 73856093ULL ^ static_cast<std::uint64_t>(iy) * 19349663ULL;
    return static_cast<std::size_t>(h & bucketMask_);
  }

  std::vector<Box> boxes_;
  std::vector<Entry> entries_;             // sorted by bucket
  std::vector<std::uint32_t> bucketStart_; // CSR offsets into entries_, size buckets + 1
  std::vector<Entry> scratch_;
  std::vector<double> extents_; // build()'s scratch
  double originX_ = 0.0;
  double originY_ = 0.0;
  double cellSize_ = 0.0;
  double inverseCellSize_ = 0.0;
  std::uint64_t bucketMask_ = 0;
};

} // namespace blast::solid
