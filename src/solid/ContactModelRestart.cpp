// The contact's state between two steps in a restart file, and the checks that it fits.
#include "blast/solid/ContactModel.h"

#include <array>
#include <string>
#include <vector>

namespace blast::solid {
namespace {
// A candidate pair with its friction state and force, as restart files hold it.
struct PairRecord {
  int node = -1;
  int face = -1;
  int slot = -1;
  int ownFace = -1;
  double stickForce = 0.0;
  double stickStiffness = 0.0;
  bool wasActive = false;
  std::array<double, 2> previousForce{};
  std::array<double, 2> contactForce{};
  double contactParameter = 0.0;
  double initialDepth = 0.0;
  double previousDepth = 0.0;
  bool isNew = true;
};
} // namespace

void ContactModel::saveState(io::RestartWriter &out, const std::string &prefix) const {
  out.putRecords(prefix + ".faces", faces_);
  std::vector<std::array<int, 3>> byNodes;
  for (const auto &[a, b, f] : facesByNodes_) {
    byNodes.push_back({a, b, f});
  }
  out.putRecords(prefix + ".faces_by_nodes", byNodes);
  out.putRecords(prefix + ".face_fragment", faceFragment_);
  out.putRecords(prefix + ".original_node", originalNode_);
  out.putRecords(prefix + ".surface_nodes", surfaceNodes_);
  out.putRecords(prefix + ".node_slot", nodeSlot_);
  out.putRecords(prefix + ".node_face_start", nodeFaceStart_);
  out.putRecords(prefix + ".node_faces", nodeFaces_);
  out.put(prefix + ".search_positions", searchPositions_);
  out.put(prefix + ".previous_positions", previousPositions_);
  out.putRecords(prefix + ".has_previous", hasPrevious_);
  out.putRecords(prefix + ".searched", searched_);
  out.putRecords(prefix + ".pending_faces", pendingFaces_);
  out.putRecords(prefix + ".pending_slots", pendingSlots_);
  out.putRecords(prefix + ".boxes", boxes_);
  std::vector<PairRecord> pairs(candidates_.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Candidate &c = candidates_[k];
    const PairForce &f = pairForces_[k];
    pairs[k] = {c.node,           c.face,          c.slot,          c.ownFace,      f.stickForce,
                f.stickStiffness, c.wasActive,     f.previousForce, f.contactForce, f.contactParameter,
                c.initialDepth,   c.previousDepth, c.isNew};
  }
  out.putRecords(prefix + ".candidates", pairs);
  out.putRecords(prefix + ".group_start", groupStart_);
  out.putIntegers(prefix + ".counts",
                  std::vector<std::int64_t>{
                      static_cast<std::int64_t>(nodeCount_), called_ ? 1 : 0, searchNeeded_ ? 1 : 0,
                      incrementalPending_ ? 1 : 0, static_cast<std::int64_t>(activeContacts_),
                      static_cast<std::int64_t>(searches_), static_cast<std::int64_t>(partialSearches_)});
  out.put(prefix + ".totals", std::vector<double>{frictionDissipated_, penaltyEnergy_});
}

void ContactModel::restoreState(const io::RestartReader &in, const std::string &prefix) {
  faces_ = in.records<Face>(prefix + ".faces");
  facesByNodes_.clear();
  for (const auto &[a, b, f] : in.records<std::array<int, 3>>(prefix + ".faces_by_nodes")) {
    facesByNodes_.emplace_back(a, b, f);
  }
  faceFragment_ = in.records<int>(prefix + ".face_fragment");
  originalNode_ = in.records<int>(prefix + ".original_node");
  surfaceNodes_ = in.records<int>(prefix + ".surface_nodes");
  nodeSlot_ = in.records<int>(prefix + ".node_slot");
  nodeFaceStart_ = in.records<int>(prefix + ".node_face_start");
  nodeFaces_ = in.records<int>(prefix + ".node_faces");
  searchPositions_ = in.reals(prefix + ".search_positions");
  previousPositions_ = in.reals(prefix + ".previous_positions");
  hasPrevious_ = in.records<char>(prefix + ".has_previous");
  searched_ = in.records<char>(prefix + ".searched");
  pendingFaces_ = in.records<int>(prefix + ".pending_faces");
  pendingSlots_ = in.records<int>(prefix + ".pending_slots");
  boxes_ = in.records<Box>(prefix + ".boxes");
  const auto pairs = in.records<PairRecord>(prefix + ".candidates");
  candidates_.resize(pairs.size());
  pairForces_.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const PairRecord &r = pairs[k];
    candidates_[k] = {r.node,         r.face,          r.slot,      r.ownFace,
                      r.initialDepth, r.previousDepth, r.wasActive, r.isNew};
    pairForces_[k] = {r.stickForce, r.stickStiffness, r.previousForce, r.contactForce, r.contactParameter};
  }
  geometryCurrent_ = false;
  groupStart_ = in.records<std::size_t>(prefix + ".group_start");
  const auto counts = in.integers(prefix + ".counts");
  in.expectCount(prefix + ".counts", 7, counts.size());
  nodeCount_ = static_cast<std::size_t>(counts[0]);
  called_ = counts[1] != 0;
  searchNeeded_ = counts[2] != 0;
  incrementalPending_ = counts[3] != 0;
  activeContacts_ = static_cast<std::size_t>(counts[4]);
  searches_ = static_cast<std::size_t>(counts[5]);
  partialSearches_ = static_cast<std::size_t>(counts[6]);
  const auto totals = in.reals(prefix + ".totals");
  in.expectCount(prefix + ".totals", 2, totals.size());
  frictionDissipated_ = totals[0];
  penaltyEnergy_ = totals[1];
  // Sizes and indices must fit together: the contact loops index by them without checks.
  const std::size_t slots = surfaceNodes_.size();
  bool fits = faceFragment_.size() == faces_.size() && nodeSlot_.size() == nodeCount_ &&
              nodeFaceStart_.size() == slots + 1 && searchPositions_.size() == 2 * slots &&
              previousPositions_.size() == 2 * slots && hasPrevious_.size() == slots &&
              searched_.size() == slots && (originalNode_.empty() || originalNode_.size() == nodeCount_);
  const auto within = [](long long value, std::size_t size) {
    return value >= 0 && static_cast<std::size_t>(value) < size;
  };
  for (const auto &face : faces_) {
    fits = fits && within(face[0], nodeCount_) && within(face[1], nodeCount_);
  }
  for (const auto &[a, b, f] : facesByNodes_) {
    fits = fits && within(f, faces_.size());
  }
  for (const int node : surfaceNodes_) {
    fits = fits && within(node, nodeCount_);
  }
  for (const int slot : nodeSlot_) {
    fits = fits && slot >= -1 && slot < static_cast<int>(slots);
  }
  for (std::size_t i = 0; fits && i < nodeFaceStart_.size(); ++i) {
    fits = nodeFaceStart_[i] >= 0 && static_cast<std::size_t>(nodeFaceStart_[i]) <= nodeFaces_.size() &&
           (i == 0 || nodeFaceStart_[i] >= nodeFaceStart_[i - 1]);
  }
  for (const int f : nodeFaces_) {
    fits = fits && within(f, faces_.size());
  }
  for (const int f : pendingFaces_) {
    fits = fits && within(f, faces_.size());
  }
  for (const int slot : pendingSlots_) {
    fits = fits && within(slot, slots);
  }
  for (const auto &c : candidates_) {
    fits = fits && within(c.node, nodeCount_) && within(c.face, faces_.size()) && within(c.slot, slots) &&
           c.ownFace >= excluded && c.ownFace < static_cast<int>(faces_.size());
  }
  for (const std::size_t start : groupStart_) {
    fits = fits && start <= candidates_.size();
  }
  if (!fits) {
    in.fail(prefix, "its contact surface and candidate pairs do not fit together (a damaged file)");
  }
  for (auto &c : candidates_) {
    c.twin = static_cast<signed char>(twinEnd(c.node, c.face)); // not in the file: the surface's
  }
}

} // namespace blast::solid
