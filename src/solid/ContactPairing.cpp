// Which node-face pairs of the contact surface may touch (ContactModel.h): never a face and its own
// nodes; next to a crack tip (a face sharing a node with one of the node's own faces) and at a split
// node's twins (a crack mouth or junction) only while the two sides close on each other (a vee
// under 5 degrees, far below any mesh angle, so never at the body's own corners).
#include "ContactGeometry.h"
#include "blast/solid/ContactModel.h"

#include <cmath>
#include <cstddef>
#include <span>

namespace blast::solid {

using namespace contact;

bool ContactModel::facesShareNode(int f, int g) const {
  const Face &a = faces_[static_cast<std::size_t>(f)];
  const Face &b = faces_[static_cast<std::size_t>(g)];
  return a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1];
}

int ContactModel::pairing(int slot, int face) const {
  const int node = surfaceNodes_[static_cast<std::size_t>(slot)];
  const Face &f = faces_[static_cast<std::size_t>(face)];
  if (f[0] == node || f[1] == node) {
    return excluded;
  }
  int ownFace = unrestricted;
  for (int k = nodeFaceStart_[static_cast<std::size_t>(slot)];
       k < nodeFaceStart_[static_cast<std::size_t>(slot) + 1]; ++k) {
    if (facesShareNode(nodeFaces_[static_cast<std::size_t>(k)], face)) {
      if (ownFace != unrestricted) {
        return excluded; // shares nodes through both own faces: a tiny closed loop, never contact
      }
      ownFace = nodeFaces_[static_cast<std::size_t>(k)];
    }
  }
  return ownFace;
}

void ContactModel::applyPairing(Candidate &c) const {
  c.ownFace = c.slot >= 0 ? pairing(c.slot, c.face) : excluded;
  c.twin = c.ownFace == excluded ? static_cast<signed char>(-1)
                                 : static_cast<signed char>(twinEnd(c.node, c.face));
}

bool ContactModel::closedVee(int node, int ownFace, int face, std::span<const double> positions) const {
  // The two faces meet at a common node (the pivot); they are opposite sides of a crack when the
  // angle between them at the pivot is below 5 degrees, far below any mesh angle, so the body's own
  // corners are never taken for a contact.
  const Face &own = faces_[static_cast<std::size_t>(ownFace)];
  const Face &other = faces_[static_cast<std::size_t>(face)];
  const int pivot = (own[0] == other[0] || own[0] == other[1]) ? own[0] : own[1];
  const int far = other[0] == pivot ? other[1] : other[0];
  if (node == pivot) {
    return false;
  }
  const Vec2 c = at(positions, pivot);
  const Vec2 u{at(positions, node).x - c.x, at(positions, node).y - c.y};
  const Vec2 w{at(positions, far).x - c.x, at(positions, far).y - c.y};
  constexpr double cosLimit = 0.99619469809174553; // cos(5 degrees)
  return dot(u, w) > cosLimit * std::sqrt(dot(u, u) * dot(w, w));
}

int ContactModel::twinEnd(int node, int face) const {
  if (originalNode_.empty()) {
    return -1;
  }
  const Face &f = faces_[static_cast<std::size_t>(face)];
  const int original = originalNode_[static_cast<std::size_t>(node)];
  for (int end = 0; end < 2; ++end) {
    const int other = f[static_cast<std::size_t>(end)];
    if (other != node && originalNode_[static_cast<std::size_t>(other)] == original) {
      return end;
    }
  }
  return -1;
}

bool ContactModel::closedTwinVee(int slot, int face, int end, std::span<const double> positions) const {
  // As closedVee() with the split node as the pivot: in contact when the node has slid along the
  // face away from its twin (a fragment's corner entering a face), or when one of its own faces lies
  // along the face (the closed sides of one crack). Otherwise the node sits at the apex of its wedge
  // beside the apex of the face's wedge, and being behind that face says nothing about penetration.
  const Face &other = faces_[static_cast<std::size_t>(face)];
  const Vec2 pivot = at(positions, other[static_cast<std::size_t>(end)]);
  const Vec2 farEnd = at(positions, other[static_cast<std::size_t>(1 - end)]);
  const Vec2 w{farEnd.x - pivot.x, farEnd.y - pivot.y};
  const int node = surfaceNodes_[static_cast<std::size_t>(slot)];
  const Vec2 p = at(positions, node);
  constexpr double cosLimit = 0.99619469809174553; // cos(5 degrees), as in closedVee()
  const Vec2 slid{p.x - pivot.x, p.y - pivot.y};
  if (dot(slid, w) > cosLimit * std::sqrt(dot(slid, slid) * dot(w, w))) {
    return true;
  }
  for (int k = nodeFaceStart_[static_cast<std::size_t>(slot)];
       k < nodeFaceStart_[static_cast<std::size_t>(slot) + 1]; ++k) {
    const Face &own = faces_[static_cast<std::size_t>(nodeFaces_[static_cast<std::size_t>(k)])];
    const Vec2 q = at(positions, own[0] == node ? own[1] : own[0]);
    const Vec2 u{q.x - p.x, q.y - p.y};
    if (dot(u, w) > cosLimit * std::sqrt(dot(u, u) * dot(w, w))) {
      return true;
    }
  }
  return false;
}

} // namespace blast::solid
