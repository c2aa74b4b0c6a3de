// Fracture in the solid's step: edges that fail by CrackInitiation open cohesive interfaces, their
// end nodes split where the failed edges cut a node's fan (Topology), and what those changes
// touch is renewed: fragments, the contact surface, and the crack network's origins. Joints
// (pre-existing cracks) open the same way before the first step.
#include "blast/core/Error.h"
#include "blast/solid/ContactModel.h"
#include "blast/solid/CrackInitiation.h"
#include "blast/solid/Fragments.h"
#include "blast/solid/JointPath.h"
#include "blast/solid/SolidModel.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace blast::solid {

bool SolidModel::insertCracks() {
  const auto &fr = settings_.fracture;
  const CrackInitiation initiation(fr);
  const std::vector<int> failing = initiation.failingEdges(topo_.edges(), stress_, x_, threads_, flagged_);
  if (failing.empty()) {
    return false;
  }
  std::vector<std::array<int, 2>> ends; // (triangle, local vertex) of each failing edge's end nodes
  for (int e : failing) {
    openInterface(e, false, ends);
  }
  for (const auto &[t, local] : ends) {
    duplicateNode(topo_.triangles[t][local]);
  }
  surfaceDirty_ = true;
  return true;
}

void SolidModel::openInterface(int e, bool joint, std::vector<std::array<int, 2>> &ends) {
  const int t = topo_.edgeTriangle[e][0], local = topo_.edgeLocal[e][0];
  const int ma = topo_.meshNode[topo_.triangles[t][local]],
            mb = topo_.meshNode[topo_.triangles[t][(local + 1) % 3]];
  const double length0 = std::hypot(mesh_.nodes[2 * mb] - mesh_.nodes[2 * ma],
                                    mesh_.nodes[2 * mb + 1] - mesh_.nodes[2 * ma + 1]);
  const double modulus =
      std::max(lame_[material_[topo_.edgeTriangle[e][0]]][1], lame_[material_[topo_.edgeTriangle[e][1]]][1]);
  const auto weight = endWeights(ma, mb, length0);
  topo_.edgeInterface[e] = joint ? interfaces_.addJoint(topo_.edges(), e, length0, modulus, weight)
                                 : interfaces_.insert(topo_.edges(), e, length0, modulus, weight);
  surfaceLoads_.addCrackFaces();
  ++topo_.version;
  ends.push_back({t, local});
  ends.push_back({t, (local + 1) % 3});
}

void SolidModel::cutJoints() {
  if (settings_.joints.empty()) {
    return;
  }
  const MeshEdges edges = topo_.edges();
  std::vector<std::array<int, 2>> ends;
  for (std::size_t j = 0; j < settings_.joints.size(); ++j) {
    std::vector<int> path;
    try {
      path = jointPath(edges, X_, settings_.joints[j]);
    } catch (const Error &e) {
      throw Error("joint " + std::to_string(j) + ": " +
                  std::string(e.what()).substr(std::string("joint: ").size()));
    }
    for (const int e : path) {
      if (topo_.edgeInterface[e] >= 0) {
        continue; // crossing joints share the edge
      }
      openInterface(e, true, ends);
    }
  }
  for (const auto &[t, local] : ends) {
    duplicateNode(topo_.triangles[t][local]);
  }
  surfaceDirty_ = true;
  fragmentsDirty_ = true;
}

void SolidModel::duplicateNode(int node) {
  const auto groups = topo_.fanGroups(node);
  if (groups.size() <= 1) {
    return;
  }
  nodesDuplicated_ = true;
  ++topo_.version;
  for (std::size_t g = 1; g < groups.size(); ++g) {
    const int copy = static_cast<int>(mass_.size());
    for (int c = 0; c < 2; ++c) {
      X_.push_back(X_[2 * node + c]);
      x_.push_back(x_[2 * node + c]);
      v_.push_back(v_[2 * node + c]);
      force_.push_back(0.0);
      constrainedDof_.push_back(constrainedDof_[2 * node + c]);
      invMass_.push_back(0.0);
    }
    mass_.push_back(0.0);
    for (auto &buffer : threadForces_) {
      buffer.resize(x_.size(), 0.0);
    }
    topo_.moveToCopy(node, copy, groups[0], groups[g]);
    interfaces_.relink(topo_.edges(), groups[g]);
    const std::size_t existing = constraints_.size();
    for (std::size_t c = 0; c < existing; ++c) {
      if (constraints_[c].dof / 2 == node) {
        Constraint added = constraints_[c];
        added.dof = 2 * copy + constraints_[c].dof % 2;
        added.previousForce = 0.0;
        constraints_.push_back(added);
      }
    }
  }
  // The fan's lumped masses split by group; momentum and kinetic energy are unchanged.
  std::vector<int> touched{node};
  for (std::size_t g = 1; g < groups.size(); ++g) {
    touched.push_back(static_cast<int>(mass_.size() - groups.size() + g));
  }
  for (int n : touched) {
    double m = 0.0;
    for (int t : topo_.nodeTriangles[n]) {
      m += lame_[material_[t]][2] * volume_[t] / 3.0;
    }
    mass_[n] = m;
    invMass_[2 * n] = invMass_[2 * n + 1] = 1.0 / m;
    minimumMass_ = std::min(minimumMass_, m);
  }
}

void SolidModel::updateFragments() {
  // Triangles are joined across every inner edge but the separated failed ones (a cohesive edge
  // with duplicated nodes still holds).
  std::vector<char> separated(topo_.edgeTriangle.size(), 0);
  for (const auto &face : interfaces_) {
    separated[static_cast<std::size_t>(face.edge)] = face.separated ? 1 : 0;
  }
  const auto fragments = Fragments::compute(topo_.edges(), separated, mass_.size());
  triangleFragment_.assign(fragments.triangleFragment().begin(), fragments.triangleFragment().end());
}

void SolidModel::updateContactSurface() {
  if (!contact_) {
    return;
  }
  std::vector<Face> faces;
  std::vector<int> fragment;
  for (std::size_t e = 0; e < topo_.edgeTriangle.size(); ++e) {
    const auto &pair = topo_.edgeTriangle[e];
    const bool free = pair[1] < 0;
    const bool separated = !free && topo_.edgeInterface[e] >= 0 &&
                           interfaces_.handedOver(static_cast<std::size_t>(topo_.edgeInterface[e]));
    if (!free && !separated) {
      continue;
    }
    for (int side = 0; side < (free ? 1 : 2); ++side) {
      if (eroded_[pair[side]] != 0) {
        continue;
      }
      faces.push_back(edgeNodes(pair[side], topo_.edgeLocal[e][side]));
      fragment.push_back(triangleFragment_[pair[side]]);
    }
  }
  // The mesh node of each node: twins at a crack mouth or junction are paired like a shared node.
  contact_->setSurface(std::move(faces), std::move(fragment), nodeCount(), topo_.meshNode);
}

void SolidModel::setCrackOrigins(std::vector<int> groups) {
  crackOrigins_ = std::move(groups);
  crackTopology_.reset(); // every crack ordered anew from the new origins
  crackTopologyVersion_ = ~std::uint64_t{0};
  crackMeasuredAt_ = ~std::uint64_t{0};
}

std::array<double, 2> SolidModel::endWeights(int a, int b, double length0) const {
  // Half the edge's length times the thickness, or the circumference at each end (axisymmetric).
  std::array<double, 2> weight{};
  for (int k = 0; k < 2; ++k) {
    const int m = k == 0 ? a : b;
    const double w = settings_.analysis == Analysis::Axisymmetric
                         ? 2.0 * std::numbers::pi * mesh_.nodes[2 * m]
                         : settings_.thickness;
    weight[k] = 0.5 * length0 * w;
  }
  return weight;
}

} // namespace blast::solid
