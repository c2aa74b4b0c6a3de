#include "blast/solid/ContactModel.h"

#include "ContactGeometry.h"

#include <blast/core/Error.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <tuple>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace blast::solid {

namespace {

void require(bool condition, const std::string &message) {
  if (!condition) {
    throw Error("contact: " + message);
  }
}

} // namespace

using namespace contact;

ContactModel::ContactModel(ContactParameters parameters) : parameters_(parameters) {
  require(std::isfinite(parameters_.penaltyStiffness) && parameters_.penaltyStiffness >= 0.0,
          "penalty stiffness must be >= 0 Pa");
  require(std::isfinite(parameters_.friction) && parameters_.friction >= 0.0,
          "friction coefficient must be >= 0");
  require(std::isfinite(parameters_.searchBuffer) && parameters_.searchBuffer >= 0.0,
          "search buffer must be >= 0 m");
  require(parameters_.tangentialStiffnessRatio > 0.0 && parameters_.tangentialStiffnessRatio <= 1.0,
          "tangential stiffness ratio must be in (0, 1]");
  require(parameters_.maxPenetrationRatio > 0.0 && parameters_.maxPenetrationRatio <= 1.0,
          "maximum penetration ratio must be in (0, 1]");
  require(parameters_.threads >= 0, "threads must be >= 0");
}

void ContactModel::setSurface(std::vector<Face> faces, std::vector<int> faceFragment, std::size_t nodeCount,
                              std::span<const int> originalNode) {
  require(faceFragment.size() == faces.size(), "one fragment id per face is needed");
  require(originalNode.empty() || originalNode.size() == nodeCount,
          "one original node id per node is needed");
  require(nodeCount < static_cast<std::size_t>(std::numeric_limits<int>::max()), "too many nodes");
  for (const Face &face : faces) {
    // The message only for a bad face: building it for each face took a fifth of this call.
    if (!(face[0] >= 0 && face[1] >= 0 && static_cast<std::size_t>(face[0]) < nodeCount &&
          static_cast<std::size_t>(face[1]) < nodeCount)) {
      require(false, "face node id outside [0, " + std::to_string(nodeCount) + ")");
    }
    require(face[0] != face[1], "a face joins a node to itself");
  }

  // Carry the friction state over to the faces that are still there (same node pair).
  std::vector<std::tuple<int, int, int>> newFaceByNodes(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    newFaceByNodes[f] = {faces[f][0], faces[f][1], static_cast<int>(f)};
  }
  std::sort(newFaceByNodes.begin(), newFaceByNodes.end());
  // Faces added and removed since the last surface: one walk along both lists sorted by nodes.
  std::vector<int> addedFaces;
  std::vector<Face> removedFaces;
  std::vector<int> newFaceOfOld(faces_.size(), -1); // the same node pair's index now, or -1
  {
    const auto nodesOf = [](const std::tuple<int, int, int> &f) {
      return Face{std::get<0>(f), std::get<1>(f)};
    };
    std::size_t i = 0, j = 0;
    while (i < newFaceByNodes.size() || j < facesByNodes_.size()) {
      if (j == facesByNodes_.size() ||
          (i < newFaceByNodes.size() && nodesOf(newFaceByNodes[i]) < nodesOf(facesByNodes_[j]))) {
        addedFaces.push_back(std::get<2>(newFaceByNodes[i++]));
      } else if (i == newFaceByNodes.size() || nodesOf(facesByNodes_[j]) < nodesOf(newFaceByNodes[i])) {
        removedFaces.push_back(nodesOf(facesByNodes_[j++]));
      } else {
        newFaceOfOld[static_cast<std::size_t>(std::get<2>(facesByNodes_[j++]))] =
            std::get<2>(newFaceByNodes[i++]);
      }
    }
    std::sort(addedFaces.begin(), addedFaces.end());
  }
  // The last search still holds for the nodes and faces that stay (they have not moved beyond the
  // buffer since): the next call then only searches around what changed, unless most did.
  const bool incremental =
      !searchNeeded_ && !incrementalPending_ && searches_ > 0 && 4 * addedFaces.size() < faces.size();
  // The kept pairs are compacted in place (a copy of the whole list per surface change was most of
  // this call, the new list's memory touched for the first time).
  std::size_t kept = 0;
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    Candidate &c = candidates_[k];
    if (!c.wasActive && !(c.initialDepth > 0.0)) {
      if (!incremental) {
        continue; // an allowance must survive, or the pair would reappear at its full depth
      }
      Candidate found; // found again, as a full search would find it: unevaluated
      found.node = c.node;
      found.face = c.face;
      c = found;
      pairForces_[k] = PairForce{};
    }
    const int now = newFaceOfOld[static_cast<std::size_t>(c.face)];
    if (now >= 0 && static_cast<std::size_t>(c.node) < nodeCount) {
      c.face = now;
      pairForces_[kept] = pairForces_[k];
      candidates_[kept++] = c;
    } else {
      frictionDissipated_ += stickEnergy(k);
    }
  }
  candidates_.resize(kept);
  pairForces_.resize(kept);
  // Faces are listed in the edge table's order, so the kept pairs mostly keep theirs.
  sortPairs();
  facesByNodes_ = std::move(newFaceByNodes);

  faces_ = std::move(faces);
  faceFragment_ = std::move(faceFragment);
  originalNode_.assign(originalNode.begin(), originalNode.end());
  nodeCount_ = nodeCount;

  // Positions at the previous call and at the last search, carried over by node id (the friction
  // increments use the first, the search's validity the second).
  std::vector<std::array<double, 2>> previousByNode;
  std::vector<int> previousNodes;
  std::vector<std::array<double, 2>> searchedAt;
  std::vector<int> searchedNodes;
  for (std::size_t slot = 0; slot < surfaceNodes_.size(); ++slot) {
    if (hasPrevious_[slot] != 0) {
      previousNodes.push_back(surfaceNodes_[slot]);
      previousByNode.push_back({previousPositions_[2 * slot], previousPositions_[2 * slot + 1]});
    }
    if (incremental && searched_[slot] != 0) {
      searchedNodes.push_back(surfaceNodes_[slot]);
      searchedAt.push_back({searchPositions_[2 * slot], searchPositions_[2 * slot + 1]});
    }
  }
  // Nodes whose own faces changed (their pairings may have): the ends of faces added or removed.
  std::vector<int> changedNodes;
  if (incremental) {
    for (const int f : addedFaces) {
      changedNodes.insert(changedNodes.end(),
                          {faces_[static_cast<std::size_t>(f)][0], faces_[static_cast<std::size_t>(f)][1]});
    }
    for (const Face &face : removedFaces) {
      changedNodes.insert(changedNodes.end(), {face[0], face[1]});
    }
  }
  nodeSlot_.assign(nodeCount_, -1);
  for (const Face &face : faces_) {
    nodeSlot_[static_cast<std::size_t>(face[0])] = 0;
    nodeSlot_[static_cast<std::size_t>(face[1])] = 0;
  }
  surfaceNodes_.clear();
  for (std::size_t n = 0; n < nodeCount_; ++n) {
    if (nodeSlot_[n] == 0) {
      nodeSlot_[n] = static_cast<int>(surfaceNodes_.size());
      surfaceNodes_.push_back(static_cast<int>(n));
    }
  }
  nodeFaceStart_.assign(surfaceNodes_.size() + 1, 0);
  for (const Face &face : faces_) {
    ++nodeFaceStart_[static_cast<std::size_t>(nodeSlot_[static_cast<std::size_t>(face[0])]) + 1];
    ++nodeFaceStart_[static_cast<std::size_t>(nodeSlot_[static_cast<std::size_t>(face[1])]) + 1];
  }
  for (std::size_t s = 0; s < surfaceNodes_.size(); ++s) {
    nodeFaceStart_[s + 1] += nodeFaceStart_[s];
  }
  nodeFaces_.assign(static_cast<std::size_t>(nodeFaceStart_.back()), -1);
  std::vector<int> cursor(nodeFaceStart_.begin(), nodeFaceStart_.end() - 1);
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    for (const int node : faces_[f]) {
      const auto slot = static_cast<std::size_t>(nodeSlot_[static_cast<std::size_t>(node)]);
      nodeFaces_[static_cast<std::size_t>(cursor[slot]++)] = static_cast<int>(f);
    }
  }
  // The pairs kept take their restriction afresh: the nodes' own faces may have changed.
  for (Candidate &c : candidates_) {
    c.slot = nodeSlot_[static_cast<std::size_t>(c.node)];
    applyPairing(c);
  }
  kept = 0;
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    if (candidates_[k].ownFace == excluded) {
      frictionDissipated_ += stickEnergy(k);
      continue;
    }
    pairForces_[kept] = pairForces_[k];
    candidates_[kept++] = candidates_[k];
  }
  candidates_.resize(kept);
  pairForces_.resize(kept);

  placeBySlot(searchedNodes, searchedAt, searchPositions_, searched_);
  pendingFaces_.clear();
  pendingSlots_.clear();
  if (incremental) {
    pendingFaces_ = std::move(addedFaces);
    for (const int node : changedNodes) {
      if (static_cast<std::size_t>(node) < nodeCount_ && nodeSlot_[static_cast<std::size_t>(node)] >= 0) {
        pendingSlots_.push_back(nodeSlot_[static_cast<std::size_t>(node)]);
      }
    }
    for (std::size_t slot = 0; slot < surfaceNodes_.size(); ++slot) {
      if (searched_[slot] == 0) {
        pendingSlots_.push_back(static_cast<int>(slot)); // new on the surface
      }
    }
    std::sort(pendingSlots_.begin(), pendingSlots_.end());
    pendingSlots_.erase(std::unique(pendingSlots_.begin(), pendingSlots_.end()), pendingSlots_.end());
  }
  placeBySlot(previousNodes, previousByNode, previousPositions_, hasPrevious_);
  geometryCurrent_ = false;
  searchNeeded_ = !incremental;
  incrementalPending_ = incremental;
}

void ContactModel::placeBySlot(std::span<const int> nodes, std::span<const std::array<double, 2>> values,
                               std::vector<double> &bySlot, std::vector<char> &present) const {
  bySlot.assign(2 * surfaceNodes_.size(), 0.0);
  present.assign(surfaceNodes_.size(), 0);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const auto node = static_cast<std::size_t>(nodes[k]);
    if (node < nodeCount_ && nodeSlot_[node] >= 0) {
      const auto slot = static_cast<std::size_t>(nodeSlot_[node]);
      bySlot[2 * slot] = values[k][0];
      bySlot[2 * slot + 1] = values[k][1];
      present[slot] = 1;
    }
  }
}

void ContactModel::groupByNode() {
  groupStart_.clear();
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    if (c == 0 || candidates_[c].node != candidates_[c - 1].node) {
      groupStart_.push_back(c);
    }
  }
  groupStart_.push_back(candidates_.size());
}

void ContactModel::openPair(std::size_t k) {
  candidates_[k].wasActive = false;
  pairForces_[k] = PairForce{};
}

double ContactModel::stickEnergy(std::size_t k) const {
  const PairForce &f = pairForces_[k];
  return f.stickStiffness > 0.0 ? 0.5 * f.stickForce * f.stickForce / f.stickStiffness : 0.0;
}

void ContactModel::sortPairs() {
  const auto key = [](const Candidate &c) { return std::tie(c.node, c.face); };
  if (std::is_sorted(candidates_.begin(), candidates_.end(),
                     [&](const Candidate &a, const Candidate &b) { return key(a) < key(b); })) {
    return;
  }
  std::vector<std::size_t> order(candidates_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return key(candidates_[a]) < key(candidates_[b]); });
  newCandidates_.resize(order.size());
  newPairForces_.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    newCandidates_[k] = candidates_[order[k]];
    newPairForces_[k] = pairForces_[order[k]];
  }
  std::swap(candidates_, newCandidates_);
  std::swap(pairForces_, newPairForces_);
}

int ContactModel::threadsFor(std::size_t items, std::size_t fewest) const {
#if defined(_OPENMP)
  return items > fewest ? (parameters_.threads > 0 ? parameters_.threads : omp_get_max_threads()) : 1;
#else
  (void)items;
  (void)fewest;
  return 1;
#endif
}

int ContactModel::team(std::size_t items, std::size_t fewest) {
  const int threads = threadsFor(items, fewest);
  if (scratch_.size() < static_cast<std::size_t>(threads)) {
    scratch_.resize(static_cast<std::size_t>(threads));
  }
  return threads;
}

void ContactModel::scatterContact(std::size_t k, std::span<double> forces) const {
  const Candidate &c = candidates_[k];
  if (!c.wasActive) {
    return;
  }
  const Face &face = faces_[static_cast<std::size_t>(c.face)];
  const auto in = 2 * static_cast<std::size_t>(c.node);
  const auto ia = 2 * static_cast<std::size_t>(face[0]);
  const auto ib = 2 * static_cast<std::size_t>(face[1]);
  const auto &force = pairForces_[k].contactForce;
  const double s = pairForces_[k].contactParameter;
  forces[in] += force[0];
  forces[in + 1] += force[1];
  forces[ia] -= (1.0 - s) * force[0];
  forces[ia + 1] -= (1.0 - s) * force[1];
  forces[ib] -= s * force[0];
  forces[ib + 1] -= s * force[1];
}

void ContactModel::addForces(std::span<const double> positions, std::span<const double> velocities, double dt,
                             std::span<double> forces) {
  const std::size_t values = 2 * nodeCount_;
  if (positions.size() < values || velocities.size() < values || forces.size() < values) {
    throw Error("contact: positions, velocities and forces need 2 values for each of the " +
                std::to_string(nodeCount_) + " nodes");
  }
  activeContacts_ = 0;
  penaltyEnergy_ = 0.0;
  if (surfaceNodes_.empty()) {
    return;
  }
  const double buffer = parameters_.searchBuffer;
  // On the solid's threads: the first node (in slot order) with a non-finite position, and whether
  // any node moved beyond the buffer since its search.
  const auto slots = static_cast<long>(surfaceNodes_.size());
  long firstBad = slots;
  bool moved = false;
  const bool searchDue = searchNeeded_;
#if defined(_OPENMP)
// clang-format off
#pragma omp parallel for schedule(static) num_threads(threadsFor(surfaceNodes_.size(), 4096)) \
    reduction(min: firstBad) reduction(||: moved)
// clang-format on
#endif
  for (long s = 0; s < slots; ++s) {
    const auto slot = static_cast<std::size_t>(s);
    const Vec2 p = at(positions, surfaceNodes_[slot]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      firstBad = std::min(firstBad, s);
    } else if (!searchDue && searched_[slot] != 0) {
      const double dx = p.x - searchPositions_[2 * slot];
      const double dy = p.y - searchPositions_[2 * slot + 1];
      moved = moved || dx * dx + dy * dy > buffer * buffer;
    }
  }
  if (firstBad < slots) {
    throw SolverError("contact: node " + std::to_string(surfaceNodes_[static_cast<std::size_t>(firstBad)]) +
                      " has a non-finite position (the solid state has diverged)");
  }
  searchNeeded_ = searchNeeded_ || moved;
  if (searchNeeded_) {
    search(positions);
  } else if (incrementalPending_) {
    searchChanges(positions);
  }

  computeFaceGeometry(positions, faceGeometry_);

  // Node groups are independent (each owns its candidates' state), so they run in parallel; the
  // forces are scattered afterwards in candidate order, so the result does not depend on threads.
  const auto groups = static_cast<long>(groupStart_.size()) - 1;
  // A few hundred groups already outweigh a parallel region's start (~microseconds).
  const int threads = team(static_cast<std::size_t>(groups), 512);
  // Each group's energies are kept apart and summed in group order, so that the totals, like the
  // forces, do not depend on which thread took which group.
  groupTotals_.assign(static_cast<std::size_t>(groups), NodeTotals{});
#if defined(_OPENMP)
#pragma omp parallel num_threads(threads)
#endif
  {
    int thread = 0;
#if defined(_OPENMP)
    thread = omp_get_thread_num();
#endif
    Scratch &scratch = scratch_[static_cast<std::size_t>(thread)];
#if defined(_OPENMP)
#pragma omp for schedule(dynamic, 256)
#endif
    for (long g = 0; g < groups; ++g) {
      processNode(groupStart_[static_cast<std::size_t>(g)], groupStart_[static_cast<std::size_t>(g) + 1],
                  positions, velocities, dt, scratch, groupTotals_[static_cast<std::size_t>(g)]);
    }
  }
  double penalty = 0.0;
  double dissipated = 0.0;
  std::size_t active = 0;
  for (const auto &totals : groupTotals_) {
    penalty += totals.penaltyEnergy;
    dissipated += totals.frictionDissipated;
    active += totals.activeContacts;
  }
  penaltyEnergy_ = penalty;
  frictionDissipated_ += dissipated;
  activeContacts_ = active;
  // In candidate order, as before; only the groups with a contact are read (a few hundred of the
  // tens of thousands late in Example 3, whose pairs would otherwise all be read again here).
  for (std::size_t g = 0; g < groupTotals_.size(); ++g) {
    if (groupTotals_[g].activeContacts == 0) {
      continue;
    }
    for (std::size_t k = groupStart_[g]; k < groupStart_[g + 1]; ++k) {
      scatterContact(k, forces);
    }
  }
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) num_threads(threadsFor(surfaceNodes_.size(), 4096))
#endif
  for (long s = 0; s < slots; ++s) {
    const auto slot = static_cast<std::size_t>(s);
    const Vec2 p = at(positions, surfaceNodes_[slot]);
    previousPositions_[2 * slot] = p.x;
    previousPositions_[2 * slot + 1] = p.y;
    hasPrevious_[slot] = 1;
  }
  called_ = true;
  geometryCurrent_ = true;
}

void ContactModel::processNode(std::size_t begin, std::size_t end, std::span<const double> positions,
                               std::span<const double> velocities, double dt, Scratch &scratch,
                               NodeTotals &totals) {
  std::vector<Hit> &hits = scratch.hits;
  std::vector<std::size_t> &order = scratch.order;
  std::vector<std::size_t> &queue = scratch.queue;
  const int node = candidates_[begin].node;
  const Vec2 p = at(positions, node);
  const std::size_t count = end - begin;

  // Node-to-face contact is decided by the nearest face of each patch of connected faces near the
  // node (by distance to the segment): the node is inside that body when it lies behind the nearest
  // face with its foot inside the face. Being merely behind some face's line is not enough: next to
  // a sharp corner a node outside the body is behind the far flank.
  hits.resize(count);
  // The faces' geometry is read in face order, scattered over the surface: fetch that of the pairs
  // a few nodes on (the next groups of this thread's run) while this one computes.
  constexpr std::size_t prefetchAhead = 24;
  const std::size_t prefetchEnd = std::min(end + prefetchAhead, candidates_.size());
  for (std::size_t c = begin + prefetchAhead; c < prefetchEnd; ++c) {
    __builtin_prefetch(&faceGeometry_[static_cast<std::size_t>(candidates_[c].face)]);
  }
  // Most nodes were in contact with nothing at the previous call: then none of their pairs needs
  // the scan below, which the pairs hidden behind a face asked every step.
  bool anyActive = false;
  for (std::size_t c = begin; c < end; ++c) {
    anyActive = anyActive || candidates_[c].wasActive;
  }
  // Whether the node was in contact at the previous call with a face joined to `face`.
  auto contactNextTo = [&](int face) {
    if (!anyActive) {
      return false;
    }
    for (std::size_t c = begin; c < end; ++c) {
      if (candidates_[c].wasActive && candidates_[c].face != face &&
          facesShareNode(candidates_[c].face, face)) {
        return true;
      }
    }
    return false;
  };
  std::size_t penetrated = 0;
  for (std::size_t i = 0; i < count; ++i) {
    Candidate &candidate = candidates_[begin + i];
    const FaceGeometry &g = faceGeometry_[static_cast<std::size_t>(candidate.face)];
    Hit &hit = hits[i];
    hit = Hit{};
    hit.distanceSquared = std::numeric_limits<double>::infinity();
    if (!(g.length > 0.0)) {
      continue;
    }
    const Vec2 ap{p.x - g.ax, p.y - g.ay};
    const double s = (ap.x * g.dx + ap.y * g.dy) / (g.length * g.length);
    const double depth = -(ap.x * g.dy - ap.y * g.dx) / g.length; // minus the gap along the outward normal
    hit.parameter = s; // the distance to the face only where a pair is penetrated (below)
    // Evaluated whole, without branches: pairs in front, behind and beside alternate at random,
    // and the branches of a short-circuit chain were mispredicted.
    const double cap = parameters_.maxPenetrationRatio * g.length;
    const bool behind = ((s >= 0.0) & (s <= 1.0) & (depth > 0.0) & (depth <= cap)) != 0;
    // A new pair (its node or face just came onto the surface: a crack exposed it) found this deep
    // did not get there by moving: penalty penetrations are ~ p / (10 E) of the face. Not at the
    // first call, whose overlaps are the given initial state (pushed apart in full).
    const double hiddenDepth = hiddenDepthRatio * g.length;
    const bool tracked = called_ && depth > hiddenDepth;
    if (tracked && behind && !candidate.wasActive) {
      if (candidate.isNew) {
        candidate.initialDepth = depth;
      } else if (candidate.previousDepth > hiddenDepth && !contactNextTo(candidate.face)) {
        // Behind the face's line already at the previous call, yet not in contact: beside the
        // face (foot outside it) or deeper than the cap. Only the depth gained since is resisted.
        // Not for a node passing on from the adjacent face: its depth was being resisted there.
        candidate.initialDepth = std::max(candidate.initialDepth, std::min(depth, candidate.previousDepth));
      }
    }
    candidate.isNew = false;
    candidate.previousDepth = depth;
    // std::clamp's branch on the sign of the depth was mispredicted as often as the pairs alternate.
    candidate.initialDepth = std::min(std::max(depth, 0.0), candidate.initialDepth);
    hit.depth = depth - candidate.initialDepth;
    hit.penetrated = behind && hit.depth > 0.0;
    if (hit.penetrated && candidate.ownFace != unrestricted) {
      hit.penetrated = closedVee(node, candidate.ownFace, candidate.face, positions);
    }
    if (hit.penetrated) {
      if (candidate.twin >= 0) {
        hit.penetrated = closedTwinVee(candidate.slot, candidate.face, candidate.twin, positions);
      }
    }
    if (tracked && behind && hit.depth > 0.0 && !hit.penetrated) {
      candidate.initialDepth = depth; // behind but not in contact (a vee): hidden, see below
      hit.depth = 0.0;
    }
    penetrated += hit.penetrated ? 1 : 0;
  }
  if (penetrated == 0 && !anyActive) {
    return; // the common case away from contact
  }
  // Flood each patch from its nearest face; only that face may be in contact. Only the patches
  // that hold a penetrated pair can select one: the flood stops once all of those are claimed.
  if (penetrated > 0) {
    for (std::size_t i = 0; i < count; ++i) {
      const FaceGeometry &g = faceGeometry_[static_cast<std::size_t>(candidates_[begin + i].face)];
      if (g.length > 0.0) {
        const Vec2 ap{p.x - g.ax, p.y - g.ay};
        const double foot = std::clamp(hits[i].parameter, 0.0, 1.0);
        const Vec2 r{ap.x - foot * g.dx, ap.y - foot * g.dy};
        hits[i].distanceSquared = dot(r, r);
      }
    }
    // Nearest first (insertion sort: a handful of candidates per node).
    order.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      std::size_t j = i;
      while (j > 0 && hits[order[j - 1]].distanceSquared > hits[i].distanceSquared) {
        order[j] = order[j - 1];
        --j;
      }
      order[j] = i;
    }
    std::size_t unclaimed = penetrated;
    const auto claim = [&](Hit &hit) {
      hit.claimed = true;
      unclaimed -= hit.penetrated ? 1 : 0;
    };
    for (std::size_t h = 0; h < count && unclaimed > 0; ++h) {
      Hit &seed = hits[order[h]];
      if (seed.claimed) {
        continue;
      }
      claim(seed);
      seed.selected = seed.penetrated;
      queue.clear();
      queue.push_back(order[h]);
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const int face = candidates_[begin + queue[q]].face;
        for (std::size_t k = 0; k < count; ++k) {
          if (!hits[k].claimed && facesShareNode(face, candidates_[begin + k].face)) {
            claim(hits[k]);
            queue.push_back(k);
          }
        }
      }
    }
  }
  // A pair behind its face but hidden (a nearer face of its patch was chosen, or a vee rule
  // excluded it) keeps its depth as the allowance: if it comes into contact later, a spring born
  // that compressed would create energy from nothing.
  for (std::size_t i = 0; i < count; ++i) {
    Candidate &candidate = candidates_[begin + i];
    const double length = faceGeometry_[static_cast<std::size_t>(candidate.face)].length;
    const double depth = hits[i].depth + candidate.initialDepth;
    if (called_ && hits[i].penetrated && !hits[i].selected && depth > hiddenDepthRatio * length) {
      candidate.initialDepth = depth;
    }
  }
  auto isSelected = [&](std::size_t c) { return hits[c - begin].selected; };
  auto tangent = [&](int faceIndex) {
    const Face &face = faces_[static_cast<std::size_t>(faceIndex)];
    const Vec2 a = at(positions, face[0]);
    const Vec2 b = at(positions, face[1]);
    const double length = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
    return length > 0.0 ? Vec2{(b.x - a.x) / length, (b.y - a.y) / length} : Vec2{};
  };
  // Motion of the node relative to the face point at parameter s over the step: from the positions
  // at the previous call when all three nodes have them (exact for the drift just taken, and
  // nothing when called twice at the same positions), else from the velocities.
  auto relativeMotion = [&](int faceIndex, double s) {
    const Face &face = faces_[static_cast<std::size_t>(faceIndex)];
    const std::array<int, 3> involved{node, face[0], face[1]};
    const std::array<double, 3> weight{1.0, -(1.0 - s), -s};
    bool fromPositions = true;
    for (const int k : involved) {
      fromPositions = fromPositions &&
                      hasPrevious_[static_cast<std::size_t>(nodeSlot_[static_cast<std::size_t>(k)])] != 0;
    }
    Vec2 motion{};
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec2 now = at(positions, involved[k]);
      const auto slot = static_cast<std::size_t>(nodeSlot_[static_cast<std::size_t>(involved[k])]);
      const Vec2 v = at(velocities, involved[k]);
      const Vec2 step =
          fromPositions ? Vec2{now.x - previousPositions_[2 * slot], now.y - previousPositions_[2 * slot + 1]}
                        : Vec2{v.x * dt, v.y * dt};
      motion.x += weight[k] * step.x;
      motion.y += weight[k] * step.y;
    }
    return motion;
  };

  // Friction dissipation over the step = work the friction forces took from the bodies (trapezoidal
  // in time, as the central-difference scheme sees it) less the change of the stick springs' energy.
  double storedBefore = 0.0;
  for (std::size_t c = begin; c < end; ++c) {
    if (candidates_[c].wasActive) {
      storedBefore += stickEnergy(c);
    }
  }
  double workOnBodies = 0.0;
  double storedAfter = 0.0;

  // A node passing onto the adjacent face keeps its stick force (re-expressed along the new face).
  for (std::size_t i = 0; i < count; ++i) {
    const Candidate &now = candidates_[begin + i];
    if (!hits[i].selected || now.wasActive) {
      continue;
    }
    for (std::size_t c = begin; c < end; ++c) {
      const Candidate &before = candidates_[c];
      if (before.wasActive && !isSelected(c) && facesShareNode(before.face, now.face)) {
        PairForce &nowForce = pairForces_[begin + i];
        nowForce.stickForce = pairForces_[c].stickForce * dot(tangent(before.face), tangent(now.face));
        nowForce.previousForce = pairForces_[c].previousForce;
        openPair(c);
        break;
      }
    }
  }
  // Contacts that opened: their force did work over the first half of the step, and the energy of
  // their stick spring is lost to friction.
  for (std::size_t c = begin; c < end; ++c) {
    const Candidate &before = candidates_[c];
    if (before.wasActive && !isSelected(c)) {
      const Face &face = faces_[static_cast<std::size_t>(before.face)];
      const Vec2 a = at(positions, face[0]);
      const Vec2 b = at(positions, face[1]);
      const Vec2 d{b.x - a.x, b.y - a.y};
      const double lengthSquared = dot(d, d);
      const Vec2 p0{p.x - a.x, p.y - a.y};
      const double s = lengthSquared > 0.0 ? std::clamp(dot(p0, d) / lengthSquared, 0.0, 1.0) : 0.0;
      const auto &previous = pairForces_[c].previousForce;
      workOnBodies += 0.5 * dot(Vec2{previous[0], previous[1]}, relativeMotion(before.face, s));
      openPair(c);
    }
  }

  // Only here, for the few nodes in contact: their shares are not needed for the others.
  const double area =
      nodeShare(static_cast<std::size_t>(candidates_[begin].slot), faceGeometry_, positions, false).tributary;
  const double mu = parameters_.friction;
  for (std::size_t i = 0; i < count; ++i) {
    const Hit &hit = hits[i];
    if (!hit.selected) {
      continue;
    }
    Candidate &contact = candidates_[begin + i];
    PairForce &force = pairForces_[begin + i];
    const FaceGeometry &g = faceGeometry_[static_cast<std::size_t>(contact.face)];
    const double length = g.length;
    const Vec2 t{g.dx / length, g.dy / length};
    const Vec2 n{t.y, -t.x};
    const double s = hit.parameter;

    const double normalStiffness = parameters_.penaltyStiffness * area / length;
    const double normalForce = normalStiffness * hit.depth;
    const double stickStiffness = parameters_.tangentialStiffnessRatio * normalStiffness;

    // Return mapping: elastic stick trial, capped at the Coulomb limit (slip).
    const Vec2 motion = relativeMotion(contact.face, s);
    double tangential = force.stickForce - stickStiffness * dot(motion, t);
    const double limit = mu * normalForce;
    if (std::abs(tangential) > limit) {
      tangential = std::copysign(limit, tangential);
    }
    const Vec2 friction{tangential * t.x, tangential * t.y};
    workOnBodies +=
        0.5 * dot(Vec2{force.previousForce[0] + friction.x, force.previousForce[1] + friction.y}, motion);
    storedAfter += 0.5 * tangential * tangential / stickStiffness;
    force.stickForce = tangential;
    force.stickStiffness = stickStiffness;
    force.previousForce = {friction.x, friction.y};
    contact.wasActive = true;

    force.contactForce = {normalForce * n.x + friction.x, normalForce * n.y + friction.y};
    force.contactParameter = s;
    totals.penaltyEnergy += 0.5 * normalForce * hit.depth + 0.5 * tangential * tangential / stickStiffness;
    ++totals.activeContacts;
  }
  totals.frictionDissipated += -workOnBodies - (storedAfter - storedBefore);
}

double ContactModel::frictionDissipated() const {
  return frictionDissipated_;
}
double ContactModel::penaltyEnergy() const {
  return penaltyEnergy_;
}
std::size_t ContactModel::activeContacts() const {
  return activeContacts_;
}
std::size_t ContactModel::searches() const {
  return searches_;
}
std::size_t ContactModel::partialSearches() const {
  return partialSearches_;
}
std::size_t ContactModel::candidatePairs() const {
  return candidates_.size();
}

} // namespace blast::solid
