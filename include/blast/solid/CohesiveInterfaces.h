#pragma once
// The cohesive interfaces of a FEM/DEM solid: one per failed edge, joining the two faces whose
// nodes the edge's failure duplicated. Each end carries the traction of CohesiveLaw on the
// effective opening of Camacho & Ortiz (1996), delta = sqrt(<dn>^2 + beta^2 ds^2) with beta = 1,
// counted from -initialOpening so that a new interface carries f_t at zero gap (no shock at
// insertion), and a penalty against overlap. Once both ends pass the critical opening the face is
// separated: only the pair's penalty acts, until its sides are a tenth of its length apart and it
// is handed over to general contact. Joints (pre-existing cracks) are separated from the start and
// have no initial branch.
#include "blast/solid/CohesiveLaw.h"
#include "blast/solid/MeshEdges.h"
#include "blast/solid/SolidSettings.h"

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace blast::solid {

struct CohesiveInterface {
  int edge = -1;
  std::array<double, 2> maxOpening{};
  std::array<double, 2> weight{}; // tributary area of each end, m^2 (length/2 x thickness)
  double initialOpening = 0.0;    // end of the stiff initial branch, m
  double length0 = 0.0;           // reference length, m
  double penalty = 0.0;           // compression penalty f_t / initialOpening, Pa/m
  std::array<double, 2> stored{};
  std::array<double, 2> dissipated{};
  bool separated = false;
  bool handedOver = false; // separated and apart enough to be contact faces
};

class CohesiveInterfaces {
public:
  explicit CohesiveInterfaces(const FractureSettings &fracture);

  // An interface on failing edge `edge` of `edges` (reference length, the larger shear modulus of
  // its two triangles, each end's tributary area): penalty factor x 2.5 mu / L (2.5 mu ~ E), its
  // initial branch preloaded to f_t (booked in insertionEnergy()). Returns its index.
  int insert(const MeshEdges &edges, int edge, double length0, double shearModulus,
             std::array<double, 2> weight);
  // A joint's interface: separated, no initial branch, the same penalty against overlap.
  int addJoint(const MeshEdges &edges, int edge, double length0, double shearModulus,
               std::array<double, 2> weight);
  // The faces keep their end nodes: after a node split moved `triangles` to a copy, their faces
  // read their nodes again (relinkAll after a restart).
  void relink(const MeshEdges &edges, std::span<const int> triangles);
  void relinkAll(const MeshEdges &edges);

  struct Changes {
    bool separated = false;  // a face lost its last cohesion (the fragments change)
    bool handedOver = false; // a face became contact surface
  };
  // Adds the interfaces' nodal forces at positions x to `force` and updates their stored and
  // dissipated energy.
  Changes addForces(std::span<const double> x, std::span<double> force);
  // The same for share `part` of `parts` only: threads may run their shares at once (each into a
  // force buffer of its own). Shares interleave in blocks, since faces inserted late are still
  // cohesive and cost more than the separated ones inserted early.
  Changes addForces(std::span<const double> x, std::span<double> force, std::size_t part, std::size_t parts);
  // Adds each spring's Gershgorin row bound, twice its stiffness (penalty x tributary area, N/m), to
  // its two nodes (StableTimeStep.h).
  void addSpringStiffness(std::span<double> rowBound) const;
  // Eroded debris: the face leaves the pair's penalty, its stored energy goes with the debris.
  void handOver(std::size_t i);

  // Whether face i has been handed over to general contact (faces()[i].handedOver, read without
  // touching the face's state).
  [[nodiscard]] bool handedOver(std::size_t i) const { return handedOver_[i] != 0; }
  // Face i's end node pairs (p, q), p on its first triangle's side, q on the second's facing it:
  // the first side runs ends[0][0] -> ends[1][0], the second ends[1][1] -> ends[0][1]. Current
  // once relink() has followed the last node split.
  [[nodiscard]] const std::array<std::array<int, 2>, 2> &ends(std::size_t i) const { return ends_[i]; }
  // Face i's two sides as node pairs, each in its triangle's order: {a0, a1} and {b0, b1}.
  [[nodiscard]] std::array<std::array<int, 2>, 2> sides(std::size_t i) const {
    const auto &e = ends_[i];
    return {{{e[0][0], e[1][0]}, {e[1][1], e[0][1]}}};
  }
  // Face i's mesh edge (faces()[i].edge, read without touching the face's state).
  [[nodiscard]] int edge(std::size_t i) const { return edges_[i]; }

  [[nodiscard]] double criticalOpening() const;                     // infinite without fracture (joints only)
  [[nodiscard]] double damage(const CohesiveInterface &face) const; // max opening / critical; 1 separated
  [[nodiscard]] double insertionEnergy() const { return insertionEnergy_; }

  [[nodiscard]] const std::vector<CohesiveInterface> &faces() const { return faces_; }
  [[nodiscard]] std::size_t size() const { return faces_.size(); }
  [[nodiscard]] bool empty() const { return faces_.empty(); }
  [[nodiscard]] const CohesiveInterface &operator[](std::size_t i) const { return faces_[i]; }
  [[nodiscard]] auto begin() const { return faces_.begin(); }
  [[nodiscard]] auto end() const { return faces_.end(); }
  // A restart's state.
  void restore(std::vector<CohesiveInterface> faces, double insertionEnergy);

private:
  // What each step of a face needs besides its state, kept beside faces_ (the state is what a
  // restart stores): each end's secant stiffness at its largest opening so far (it changes only
  // when that opening grows), and the law's constants of its initial branch.
  struct Cached {
    std::array<double, 2> stiffness{};
    double preload = 0.0;               // stored energy per area of the initial branch (a zipped end's)
    CohesiveLaw::InitialBranch initial; // the law's constants of this face's initial branch
  };
  void append(const CohesiveInterface &face, const MeshEdges &edges);
  [[nodiscard]] static std::array<double, 2> springBoundOf(const CohesiveInterface &face);
  void link(std::size_t face, const MeshEdges &edges);
  void cacheLaw(std::size_t face);

  FractureSettings fracture_;
  std::optional<CohesiveLaw> law_; // with fracture; joints need none
  std::vector<CohesiveInterface> faces_;
  std::vector<Cached> cached_;
  // Each face's end node pairs (p, q) and each end's spring row bound 2 x penalty x weight (N/m),
  // apart from cached_: the step's bound reads only these.
  std::vector<std::array<std::array<int, 2>, 2>> ends_;
  std::vector<int> edges_; // faces_[i].edge
  std::vector<std::array<double, 2>> springBound_;
  // faces_[i].handedOver, one byte per face: the per-step loops skip handed-over faces (most of a
  // shattered block's) without loading their state.
  std::vector<char> handedOver_;
  double insertionEnergy_ = 0.0;
};

} // namespace blast::solid
