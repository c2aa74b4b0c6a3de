// What a SolidModel reports of its state: an inverted triangle, element Jacobians, stresses and strain
// energy, damage, the energy balance, boundary faces and the volume they enclose, reactions and loads, the
// pressure work accounts, the crack network and the fragments.
#include "OrderedSums.h"
#include "blast/core/Error.h"
#include "blast/core/NumberText.h"
#include "blast/solid/ContactModel.h"
#include "blast/solid/CorotationalTriangle.h"
#include "blast/solid/SolidModel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace blast::solid {

std::string SolidModel::invertedMessage(std::size_t t, double jacobian, const std::string &why) const {
  const auto &tri = topo_.triangles[t];
  const double cx = (x_[2 * tri[0]] + x_[2 * tri[1]] + x_[2 * tri[2]]) / 3.0;
  const double cy = (x_[2 * tri[0] + 1] + x_[2 * tri[1] + 1] + x_[2 * tri[2] + 1]) / 3.0;
  return "solid: triangle " + std::to_string(t) + " at (" + numberText(cx) + ", " + numberText(cy) +
         ") m is inverted (J = " + numberText(jacobian) + ") at t = " + numberText(time_) + " s" + why +
         ": the time step or the loads are too large";
}

double SolidModel::planeJacobian(std::size_t t) const {
  return corotational(t).planeJacobian();
}

CorotationalTriangle SolidModel::corotational(std::size_t t) const {
  const auto &tri = topo_.triangles[t];
  const double x0 = x_[2 * tri[0]], y0 = x_[2 * tri[0] + 1];
  const double hoop = settings_.analysis == Analysis::Axisymmetric
                          ? (x0 + x_[2 * tri[1]] + x_[2 * tri[2]]) * inverseRadius3_[t]
                          : 1.0;
  return CorotationalTriangle::of(x_[2 * tri[1]] - x0, x_[2 * tri[1] + 1] - y0, x_[2 * tri[2]] - x0,
                                  x_[2 * tri[2] + 1] - y0, inverseShape_[t], hoop);
}

double SolidModel::elementStrainEnergy(std::size_t t) const {
  const auto &m = lame_[material_[t]];
  return corotational(t).strainEnergy(m[0], m[1], volume_[t]);
}

std::vector<std::array<double, 4>> SolidModel::stresses() const {
  std::vector<std::array<double, 4>> out(topo_.triangles.size());
  for (std::size_t t = 0; t < topo_.triangles.size(); ++t) {
    if (eroded_[t] != 0) {
      continue;
    }
    const auto g = corotational(t);
    const auto &m = lame_[material_[t]];
    out[t] = g.cauchy(g.stress(m[0], 2.0 * m[1]));
  }
  return out;
}

std::vector<double> SolidModel::triangleDamage() const {
  std::vector<double> damage(topo_.triangles.size(), 0.0);
  if (interfaces_.empty()) {
    return damage;
  }
  for (const auto &face : interfaces_) {
    const double d = interfaces_.damage(face);
    for (int t : topo_.edgeTriangle[face.edge]) {
      damage[t] = std::max(damage[t], d);
    }
  }
  return damage;
}

EnergyBalance SolidModel::energies() const {
  EnergyBalance e;
  const auto n = static_cast<long>(mass_.size());
  const double gx = settings_.gravity[0], gy = settings_.gravity[1];
  const auto [kinetic, gravityWork] = detail::orderedSums<2>(n, threads_, 20000, [&](long i) {
    return std::array<double, 2>{0.5 * mass_[i] * (v_[2 * i] * v_[2 * i] + v_[2 * i + 1] * v_[2 * i + 1]),
                                 mass_[i] *
                                     (gx * (x_[2 * i] - X_[2 * i]) + gy * (x_[2 * i + 1] - X_[2 * i + 1]))};
  });
  const auto nt = static_cast<long>(topo_.triangles.size());
  const auto [strain] = detail::orderedSums<1>(nt, threads_, 20000, [&](long t) {
    return std::array<double, 1>{eroded_[t] != 0 ? 0.0 : elementStrainEnergy(static_cast<std::size_t>(t))};
  });
  e.kinetic = kinetic;
  e.strain = strain;
  for (const auto &face : interfaces_) {
    e.cohesiveStored += face.stored[0] + face.stored[1];
    e.fractureDissipated += face.dissipated[0] + face.dissipated[1];
  }
  if (contact_) {
    e.contactStored = contact_->penaltyEnergy();
    e.frictionDissipated = contact_->frictionDissipated();
  }
  e.dampingDissipated = dampingDissipated_;
  e.eroded = erodedEnergy_;
  e.externalWork = externalWork_ + constraintWork_ + gravityWork + interfaces_.insertionEnergy();
  // Before the first step the state is the initial one (an initial velocity included): nothing has
  // been exchanged yet.
  e.initial = !started_ && steps_ == 0 ? e.kinetic + e.strain : initialEnergy_;
  return e;
}

std::vector<std::array<int, 2>> SolidModel::boundaryFaces(const std::string &name) const {
  const int group = mesh_.groupId(name);
  std::vector<std::array<int, 2>> faces;
  if (group < 0) {
    return faces;
  }
  for (const auto &[t, local] : topo_.groupFaces[group]) {
    faces.push_back(edgeNodes(t, local));
  }
  return faces;
}

double SolidModel::enclosedArea(const std::string &name) const {
  // The faces run clockwise around a hole (material on their left): minus the shoelace sum.
  double area = 0.0;
  for (const auto &[a, b] : boundaryFaces(name)) {
    area -= 0.5 * (x_[2 * a] * x_[2 * b + 1] - x_[2 * b] * x_[2 * a + 1]);
  }
  return area;
}

double SolidModel::enclosedVolume(const std::string &name) const {
  if (settings_.analysis == Analysis::PlaneStrain) {
    return enclosedArea(name) * settings_.thickness;
  }
  // Green: the revolved volume 2 pi \int r dA = 2 pi \oint r^2/2 dz (counter-clockwise).
  double volume = 0.0;
  for (const auto &[a, b] : boundaryFaces(name)) {
    const double ra = x_[2 * a], rb = x_[2 * b];
    volume -= 2.0 * std::numbers::pi * (x_[2 * b + 1] - x_[2 * a + 1]) * (ra * ra + ra * rb + rb * rb) / 6.0;
  }
  return volume;
}

std::array<double, 2> SolidModel::reactionForce(const std::string &name) const {
  std::array<double, 2> total{0.0, 0.0};
  std::vector<int> nodes;
  for (const auto &face : boundaryFaces(name)) {
    nodes.insert(nodes.end(), face.begin(), face.end());
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  for (int node : nodes) {
    for (int c = 0; c < 2; ++c) {
      if (constrainedDof_[2 * node + c] != 0) {
        // Quasi-static reaction: what the constraint adds to balance the other forces.
        total[c] -= force_[2 * node + c] + mass_[node] * settings_.gravity[c];
      }
    }
  }
  return total;
}

std::array<double, 2> SolidModel::appliedLoad(const std::string &name) const {
  return surfaceLoads_.resultant(mesh_.groupId(name));
}

std::vector<PressureWork> SolidModel::pressureWork(const std::string &boundary) const {
  const int group = mesh_.groupId(boundary);
  if (group < 0) {
    throw Error("solid: no boundary named '" + boundary + "'");
  }
  return surfaceLoads_.pressureWork(loadState(), group, topo_.groupFaces[group].size());
}

std::vector<PressureWork> SolidModel::crackPressureWork() const {
  return surfaceLoads_.crackPressureWork(loadState());
}

const CrackNetwork &SolidModel::crackNetwork() const {
  if (interfaces_.empty()) {
    crackTopology_.reset();
    crackMeasuredAt_ = ~std::uint64_t{0};
    return crackTopology_.network();
  }
  // Which faces form which crack changes only when an edge fails or a node splits: the rest is
  // the faces' state, measured afresh once the forces (and so positions or damage) have moved on.
  const bool sameTopology =
      crackTopologyVersion_ == topo_.version && crackTopology_.network().faces.size() == interfaces_.size();
  if (sameTopology && crackMeasuredAt_ == forceEvaluations_) {
    return crackTopology_.network(); // measured in this state already
  }
  if (!sameTopology) {
    std::vector<int> failed;
    failed.reserve(interfaces_.size());
    for (const auto &face : interfaces_) {
      failed.push_back(face.edge);
    }
    crackTopology_.extend(failed, topo_.edges(), topo_.meshNode, topo_.meshNodeGroups, crackOrigins_);
    crackTopologyVersion_ = topo_.version;
  }
  auto &network = crackTopology_.network();
  std::vector<CrackFaceState> state(interfaces_.size());
  for (std::size_t i = 0; i < interfaces_.size(); ++i) {
    const auto &face = interfaces_[i];
    const auto &tri = topo_.edgeTriangle[face.edge];
    state[i].separated = face.separated;
    state[i].damage = interfaces_.damage(face);
    // A face of eroded debris holds no gap: it is reported closed (the frozen debris would
    // otherwise open a gap as its neighbour moves on).
    state[i].shut = eroded_[tri[0]] != 0 || eroded_[tri[1]] != 0;
  }
  measureCracks(network, x_, state);
  crackMeasuredAt_ = forceEvaluations_;
  return network;
}

std::vector<FragmentSummary> SolidModel::fragments() const {
  int count = 0;
  for (int f : triangleFragment_) {
    count = std::max(count, f + 1);
  }
  std::vector<FragmentSummary> out(static_cast<std::size_t>(count));
  std::vector<int> nodeFragment(mass_.size(), -1);
  for (std::size_t t = 0; t < topo_.triangles.size(); ++t) {
    out[triangleFragment_[t]].triangles++;
    for (int node : topo_.triangles[t]) {
      nodeFragment[node] = triangleFragment_[t];
    }
  }
  for (std::size_t i = 0; i < mass_.size(); ++i) {
    auto &f = out[nodeFragment[i]];
    f.mass += mass_[i];
    for (int c = 0; c < 2; ++c) {
      f.center[c] += mass_[i] * x_[2 * i + c];
      f.velocity[c] += mass_[i] * v_[2 * i + c];
    }
  }
  for (auto &f : out) {
    for (int c = 0; c < 2; ++c) {
      f.center[c] /= f.mass;
      f.velocity[c] /= f.mass;
    }
  }
  return out;
}

} // namespace blast::solid
