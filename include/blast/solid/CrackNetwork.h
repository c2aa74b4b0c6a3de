#pragma once
// The cracks of a SolidModel as data for a coupling: connected chains of failed edges.
#include "blast/solid/MeshEdges.h"

#include <array>
#include <span>
#include <vector>

namespace blast::solid {

// One failed edge: its two faces (node pairs, material on the left of b - a), current geometry.
struct CrackFace {
  int edge = -1;                   // failed-edge index (stable over the run)
  std::array<int, 2> sideA{};      // nodes on the first triangle's side
  std::array<int, 2> sideB{};      // nodes on the second triangle's side (a2, b2 facing a1, b1)
  std::array<double, 2> opening{}; // normal gap at each end, m (negative: closed/pressed)
  std::array<double, 2> sliding{}; // tangential offset at each end, m
  double length = 0.0;             // current length (mean of both sides), m
  double damage = 0.0;             // max opening / critical opening, 1 when fully separated
  bool separated = false;          // no cohesion left (faces are contact faces)
};

struct Crack {
  std::vector<int> faces;      // indices into CrackNetwork::faces
  double length = 0.0;         // m
  double meanOpening = 0.0;    // length-weighted mean of the end openings, m
  double area = 0.0;           // integral of the opening along the crack, m^2
  std::vector<int> boundaries; // boundary group ids the crack touches
  // Faces ordered by hop distance from its origin: the first touched boundary among the origins
  // crackTopology is given (the chambers' walls, where the gas gets in), else the first touched
  // (a path outwards from it when the crack is a chain); equal to `faces` when the crack touches
  // no boundary.
  std::vector<int> orderedFaces;
  [[nodiscard]] bool touches(int group) const;
};

struct CrackNetwork {
  std::vector<CrackFace> faces;
  std::vector<Crack> cracks;
  [[nodiscard]] double totalLength() const;
};

// The state of failed edge i beside the geometry: whether it has separated, its damage, and
// whether it holds no gap (a face of eroded debris is reported closed).
struct CrackFaceState {
  bool separated = false;
  double damage = 0.0;
  bool shut = false;
};

// Sets the faces' current length, end openings and sliding from the node positions, and each
// crack's length, mean opening and area (the integral of the opening, closed ends counting 0),
// whatever they held before.
void measureCracks(CrackNetwork &network, std::span<const double> positions,
                   std::span<const CrackFaceState> state);

} // namespace blast::solid
