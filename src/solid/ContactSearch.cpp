// The contact's broad phase: which surface nodes may reach which faces before the next search (a
// box around each face, grown by what the two may move towards each other, in a uniform grid),
// searched over the whole surface or only where nodes moved beyond the buffer.
#include "ContactGeometry.h"
#include "blast/solid/ContactModel.h"

#include <algorithm>
#include <cmath>
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace blast::solid {

using namespace contact;

Box ContactModel::searchBox(std::span<const double> positions, std::size_t f, double reach) const {
  const Vec2 a = at(positions, faces_[f][0]);
  const Vec2 b = at(positions, faces_[f][1]);
  const double radius = searchRadius(a, b, reach, parameters_.maxPenetrationRatio);
  return Box{std::min(a.x, b.x) - radius, std::min(a.y, b.y) - radius, std::max(a.x, b.x) + radius,
             std::max(a.y, b.y) + radius};
}

void ContactModel::addCandidate(std::span<const double> positions, std::size_t slot, std::size_t f,
                                double reach, std::vector<Candidate> &out) const {
  const Vec2 p = at(positions, surfaceNodes_[slot]);
  const Vec2 a = at(positions, faces_[f][0]);
  const Vec2 b = at(positions, faces_[f][1]);
  const double radius = searchRadius(a, b, reach, parameters_.maxPenetrationRatio);
  if (!(squaredDistanceToSegment(p, a, b) <= radius * radius)) {
    return; // most of a box's corners are beyond the radius: tested before the pairing's loops
  }
  Candidate c;
  c.node = surfaceNodes_[slot];
  c.face = static_cast<int>(f);
  c.slot = static_cast<int>(slot);
  applyPairing(c);
  if (c.ownFace != excluded) {
    out.push_back(c);
  }
}

void ContactModel::search(std::span<const double> positions) {
  // Until the next search every node moves at most a buffer: distances change by at most 2.
  const double reach = 2.0 * parameters_.searchBuffer;
  boxes_.resize(faces_.size());
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    boxes_[f] = searchBox(positions, f, reach);
  }
  grid_.build(boxes_);

  // Threads take contiguous runs of slots and their pairs are joined in slot order: the list is the
  // one a single thread finds (a shattered block's search is thousands of slots).
  const std::size_t slots = surfaceNodes_.size();
  const int threads = team(slots, 4096);
#if defined(_OPENMP)
#pragma omp parallel num_threads(threads)
#endif
  {
    std::size_t thread = 0;
    std::size_t teamSize = 1;
#if defined(_OPENMP)
    thread = static_cast<std::size_t>(omp_get_thread_num());
    teamSize = static_cast<std::size_t>(omp_get_num_threads());
#endif
    std::vector<Candidate> &found = scratch_[thread].found;
    found.clear();
    for (std::size_t slot = slots * thread / teamSize; slot < slots * (thread + 1) / teamSize; ++slot) {
      const Vec2 p = at(positions, surfaceNodes_[slot]);
      const std::size_t first = found.size();
      grid_.forEachBoxContaining(p.x, p.y,
                                 [&](std::size_t f) { addCandidate(positions, slot, f, reach, found); });
      std::sort(found.begin() + static_cast<std::ptrdiff_t>(first), found.end(),
                [](const Candidate &x, const Candidate &y) { return x.face < y.face; });
      searchPositions_[2 * slot] = p.x;
      searchPositions_[2 * slot + 1] = p.y;
    }
  }
  newCandidates_.clear();
  for (std::size_t t = 0; t < static_cast<std::size_t>(threads); ++t) {
    newCandidates_.insert(newCandidates_.end(), scratch_[t].found.begin(), scratch_[t].found.end());
  }
  searched_.assign(surfaceNodes_.size(), 1);
  incrementalPending_ = false;

  // Merge the friction state of pairs found again (both lists are sorted by node, then face). A
  // pair in contact is always found again: its distance is below the search radius.
  newPairForces_.assign(newCandidates_.size(), PairForce{});
  std::size_t j = 0;
  for (std::size_t k = 0; k < newCandidates_.size(); ++k) {
    Candidate &c = newCandidates_[k];
    while (j < candidates_.size() &&
           std::tie(candidates_[j].node, candidates_[j].face) < std::tie(c.node, c.face)) {
      ++j;
    }
    if (j < candidates_.size() && candidates_[j].node == c.node && candidates_[j].face == c.face) {
      const Candidate found = c;
      c = candidates_[j];
      c.slot = found.slot;
      c.ownFace = found.ownFace;
      c.twin = found.twin;
      newPairForces_[k] = pairForces_[j];
    }
  }
  std::swap(candidates_, newCandidates_);
  std::swap(pairForces_, newPairForces_);
  groupByNode();
  searchNeeded_ = false;
  ++searches_;
}

void ContactModel::searchChanges(std::span<const double> positions) {
  // Until the next full search a node moves at most 2 buffers from where it is now (its old search
  // point may lie a buffer behind), and so may each end of a face: pairs found within 4 buffers
  // (plus the penetration cap) stay complete until then.
  const double reach = 4.0 * parameters_.searchBuffer;
  newCandidates_.clear();
  // The nodes whose own faces changed, or that are new on the surface, against every face.
  if (!pendingSlots_.empty()) {
    boxes_.resize(faces_.size());
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      boxes_[f] = searchBox(positions, f, reach);
    }
    grid_.build(boxes_);
    for (const int slot : pendingSlots_) {
      const Vec2 p = at(positions, surfaceNodes_[static_cast<std::size_t>(slot)]);
      grid_.forEachBoxContaining(p.x, p.y, [&](std::size_t f) {
        addCandidate(positions, static_cast<std::size_t>(slot), f, reach, newCandidates_);
      });
    }
  }
  // Every node against the new faces.
  if (!pendingFaces_.empty()) {
    boxes_.resize(pendingFaces_.size());
    for (std::size_t k = 0; k < pendingFaces_.size(); ++k) {
      boxes_[k] = searchBox(positions, static_cast<std::size_t>(pendingFaces_[k]), reach);
    }
    grid_.build(boxes_);
    for (std::size_t slot = 0; slot < surfaceNodes_.size(); ++slot) {
      const Vec2 p = at(positions, surfaceNodes_[slot]);
      grid_.forEachBoxContaining(p.x, p.y, [&](std::size_t k) {
        addCandidate(positions, slot, static_cast<std::size_t>(pendingFaces_[k]), reach, newCandidates_);
      });
    }
  }
  // The new pairs join those kept from the last search (restricted afresh by setSurface), the kept
  // state first where both found a pair.
  const auto key = [](const Candidate &c) { return std::tie(c.node, c.face); };
  std::sort(newCandidates_.begin(), newCandidates_.end(),
            [&](const Candidate &x, const Candidate &y) { return key(x) < key(y); });
  // Merged by (node, face) into the scratch lists (kept across calls: fresh pages of megabytes
  // cost more than the merge), each pair once.
  auto &merged = mergedCandidates_;
  auto &mergedForces = newPairForces_;
  merged.clear();
  mergedForces.clear();
  std::size_t j = 0;
  const auto append = [&](const Candidate &c, const PairForce &force) {
    if (merged.empty() || key(merged.back()) != key(c)) {
      merged.push_back(c);
      mergedForces.push_back(force);
    }
  };
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    for (; j < newCandidates_.size() && key(newCandidates_[j]) < key(candidates_[k]); ++j) {
      append(newCandidates_[j], PairForce{});
    }
    append(candidates_[k], pairForces_[k]);
  }
  for (; j < newCandidates_.size(); ++j) {
    append(newCandidates_[j], PairForce{});
  }
  std::swap(candidates_, merged);
  std::swap(pairForces_, mergedForces);
  groupByNode();
  for (std::size_t slot = 0; slot < surfaceNodes_.size(); ++slot) {
    if (searched_[slot] == 0) {
      const Vec2 p = at(positions, surfaceNodes_[slot]);
      searchPositions_[2 * slot] = p.x;
      searchPositions_[2 * slot + 1] = p.y;
      searched_[slot] = 1;
    }
  }
  pendingFaces_.clear();
  pendingSlots_.clear();
  incrementalPending_ = false;
  ++partialSearches_;
}

} // namespace blast::solid
