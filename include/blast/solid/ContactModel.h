#pragma once
// Frictional contact between free faces of the FEM/DEM mesh (outer boundary, borehole, crack
// faces, fragments): O(N) binning broad phase, node-to-face penalty normal force and Coulomb
// friction with a regularised stick state. Forces are per unit thickness (plane strain) or
// include the 2*pi*r weight (axisymmetric), matching the solid's nodal forces.
//
// Normal law: a node that has penetrated a face by a depth d feels the contact pressure
// p = penaltyStiffness * d / L (L: the face's current length, so penaltyStiffness is a modulus in
// Pa, like Munjiza's penalty, and penetrations scale with the mesh), applied over the node's
// tributary length (half of each of its own faces; axisymmetric: the ring area of that length).
// The force acts along the face's outward normal on the node and, with the opposite sign, on the
// face's two nodes in the ratio of the contact point's parameter, so linear and angular momentum
// are conserved. Every node is checked against every face of the other surfaces ("two-pass").
// A node is in contact with a body when it lies behind the body's face nearest to it (one face
// per patch of connected faces), with its foot inside that face; so a node sliding across the
// joint of two faces never feels both, and a node beside a sharp corner is not pulled in.
//
// Friction: per contact pair a tangential stick spring of stiffness tangentialStiffnessRatio * k_n
// is loaded by the relative tangential motion; when its force exceeds friction * |normal force|
// the pair slips (return mapping). The dissipation is the work the friction forces take from the
// bodies, trapezoidal in time as the central-difference scheme sees it, less the change of the
// stick springs' energy (in steady sliding: friction * N * slip distance). The stick force is
// handed over when a node passes onto the adjacent face; when a contact opens, its stick energy
// counts as dissipated. Node groups are resolved in parallel (OpenMP) on large surfaces.
#include "blast/io/RestartFile.h"
#include "blast/solid/SpatialGrid.h"

#include <array>
#include <cstddef>
#include <limits>
#include <span>
#include <tuple>
#include <vector>

namespace blast::solid {

struct ContactParameters {
  double penaltyStiffness = 0.0; // Pa: contact pressure per unit penetration relative to the face length
  double friction = 0.0;         // Coulomb coefficient (1)
  double tangentialStiffnessRatio = 0.1; // stick spring / normal penalty (1), in (0, 1]
  double searchBuffer = 0.0; // m: re-search when a node moved more than this since the last search
  bool axisymmetric = false; // weight forces by 2*pi*r (x is the radius)
  // A node deeper behind a face than this fraction of the face's length is not in contact with it:
  // it is then the face's own body (e.g. the far vertex of its triangle), not a penetration. Real
  // penetrations must stay well below it (choose penaltyStiffness accordingly).
  double maxPenetrationRatio = 0.3; // (1)
  int threads = 0;                  // OpenMP threads for the node groups; 0: all available
};

// A free face: two node ids ordered so that the material lies to the LEFT of (b - a),
// i.e. the outward normal is (dy, -dx)/|d| for d = b - a.
using Face = std::array<int, 2>;

class ContactModel {
public:
  // Throws blast::Error for a negative penalty, friction or buffer, or a ratio outside (0, 1].
  explicit ContactModel(ContactParameters parameters);

  // Call when the topology changes (a crack opened, faces were added). `faceFragment[i]` is the
  // fragment id of face i, kept for diagnostics: pairing does not depend on it, since faces of one
  // fragment (the two sides of a crack that has not cut through) must contact too; the
  // nearest-face rule and maxPenetrationRatio tell a penetration from the face's own body. A face
  // is never paired with its own nodes; a node and a face sharing a node with one of the node's
  // own faces (the two sides of a crack next to its tip) only while those two faces form a closed
  // vee (under 5 degrees, far below any mesh angle, so never at the body's own corners). The
  // friction state of the contacts is kept for faces that are still present (same node pair).
  // `originalNode` (empty, or one entry per node) names the mesh node each node was duplicated from:
  // a face ending at a twin of the node (same original node: a crack mouth or junction, where the
  // wedges around the split node meet at one point) is treated like a face sharing the node, i.e. in
  // contact only while one of the node's own faces closes on it (the two sides of one crack) or the
  // node has slid along it away from the twin (a fragment's corner entering it), since beside a
  // common apex being "behind" another wedge's face says nothing about penetration. Throws
  // blast::Error for node ids outside [0, nodeCount), a face with equal nodes, or sizes that do not match.
  void setSurface(std::vector<Face> faces, std::vector<int> faceFragment, std::size_t nodeCount,
                  std::span<const int> originalNode = {});

  // Adds contact and friction forces for the current state into `forces` (2 per node, same layout as
  // positions: x0, y0, x1, y1, ...). Accumulates the friction dissipation over the step. The slip
  // increment of a pair is its relative tangential displacement since the previous call (so a second
  // call at the same positions adds no slip); `velocities` x `dt` stands in for nodes that were not
  // on the surface at the previous call. No allocation once the candidate lists have reached their
  // working size. Throws blast::SolverError for non-finite positions.
  void addForces(std::span<const double> positions, std::span<const double> velocities, double dt,
                 std::span<double> forces);

  // Largest spring stiffness a node can see (for the stable step: omega^2 = k / m_node), N/m: a
  // Gershgorin bound 4 k_n over the surface nodes (2 for the node and the face's nodes moving
  // against each other, 2 for both passes of a conforming pair), with k_n from the node's own faces.
  // Evaluated at the last addForces() positions (0 before the first on the current surface or after a
  // restore); the overload evaluates it at `positions` without changing any state.
  [[nodiscard]] double maxNodalStiffness() const;
  [[nodiscard]] double maxNodalStiffness(std::span<const double> positions) const;
  // Adds each surface node's bound 4 k_n above (N/m; axisymmetric: with the ring weight) to
  // `rowBound` (one entry per node), its Gershgorin row bound on the penalty springs: alone, they
  // allow the step 2 / sqrt(4 k_n / m_node). This and the overload above evaluate the geometry
  // afresh (and allocate): call them when the step is recomputed, not every step.
  void addNodalStiffness(std::span<const double> positions, std::span<double> rowBound) const;

  [[nodiscard]] double frictionDissipated() const; // J (per unit thickness in plane strain)
  // J stored now in the normal penalty springs and in the tangential stick springs (recoverable).
  [[nodiscard]] double penaltyEnergy() const;
  [[nodiscard]] std::size_t activeContacts() const; // node-face pairs in contact at the last call
  [[nodiscard]] std::size_t searches() const;       // broad-phase searches done so far
  // Searches only around what a surface change brought (new faces, nodes whose faces changed),
  // done instead of a full one while the last full search still holds for the rest.
  [[nodiscard]] std::size_t partialSearches() const;
  [[nodiscard]] std::size_t candidatePairs() const; // node-face pairs kept by the last search
  [[nodiscard]] const ContactParameters &parameters() const { return parameters_; }

  // The whole state between two addForces calls (surface, candidates and their friction state,
  // the last search's positions, the totals) under entries "<prefix>.*" of a restart file: a model
  // of the same parameters given it continues bit for bit.
  void saveState(io::RestartWriter &out, const std::string &prefix) const;
  void restoreState(const io::RestartReader &in, const std::string &prefix);

private:
  // A node-face pair, as every step's first pass over all of them reads and updates it; its
  // friction state and force (PairForce, at the same index) are read only in contact. Late in
  // Example 3 tens of thousands of pairs are kept and a few hundred touch: the pass streams these
  // 40 bytes a pair instead of 104.
  struct Candidate {
    int node = -1;    // node id
    int face = -1;    // face index
    int slot = -1;    // surface-node slot of `node`
    int ownFace = -1; // see pairing()
    // m: depth the pair had, far deeper than a penalty penetration, when it was hidden (a nearer
    // face of its patch, a vee rule), new (a crack just brought its node or face onto the
    // surface), or already behind the face's line at the previous call while beside the face or
    // beyond maxPenetrationRatio (a fragment's corner turning under a face, a face stretching).
    // Only deeper penetration is resisted, and the allowance shrinks as the node backs out: a
    // spring born compressed would create energy from nothing (Example 3's spikes).
    double initialDepth = 0.0;
    double previousDepth = 0.0; // m: depth behind the face's line at the previous call
    bool wasActive = false;     // in contact at the previous call
    bool isNew = true;          // not evaluated yet (its node or face may have just come onto the surface)
    // twinEnd(node, face), kept with ownFace: asked of every pair behind its face every step, it
    // depends only on the surface (in the padding, the pair's 40 bytes stay 40).
    signed char twin = -1;
  };
  // A pair's friction state and contact force: all zero unless it is in contact (wasActive).
  struct PairForce {
    double stickForce = 0.0;               // tangential stick force along the face tangent (b - a), N
    double stickStiffness = 0.0;           // its spring stiffness at the last update, N/m
    std::array<double, 2> previousForce{}; // friction force on the node at the previous call, N
    std::array<double, 2> contactForce{};  // total force on the node now (reaction on the face), N
    double contactParameter = 0.0;         // foot of the node on the face now
  };
  struct Hit {
    double distanceSquared = 0.0; // to the face segment, m^2
    double depth = 0.0;           // behind the face's line, m
    double parameter = 0.0;       // foot of the node = a + parameter (b - a)
    bool penetrated = false;      // foot inside the face and 0 < depth <= the cap
    bool claimed = false;         // its patch has been resolved
    bool selected = false;        // the nearest face of its patch, penetrated
  };
  struct Scratch { // per thread
    std::vector<Hit> hits;
    std::vector<std::size_t> order;
    std::vector<std::size_t> queue;
    std::vector<Candidate> found; // a full search's pairs of the thread's slots
  };
  struct NodeTotals {
    double penaltyEnergy = 0.0;
    double frictionDissipated = 0.0;
    std::size_t activeContacts = 0;
  };
  struct FaceGeometry {
    double ax = 0.0, ay = 0.0; // first node, m
    double dx = 0.0, dy = 0.0; // b - a, m
    double length = 0.0;       // m
  };

  void search(std::span<const double> positions);
  void searchChanges(std::span<const double> positions);
  // Where the pairs of face f lie while a node and the face may move `reach` (m) towards each other.
  [[nodiscard]] Box searchBox(std::span<const double> positions, std::size_t f, double reach) const;
  // Appends the pair (slot, f) to `out` unless excluded or beyond the search radius.
  void addCandidate(std::span<const double> positions, std::size_t slot, std::size_t f, double reach,
                    std::vector<Candidate> &out) const;
  // The threads for a loop over `items` (one below `fewest`, else the solid's), each with its
  // scratch.
  int team(std::size_t items, std::size_t fewest);
  // The threads for a loop over `items`: one below `fewest`, else the solid's.
  [[nodiscard]] int threadsFor(std::size_t items, std::size_t fewest) const;
  // Pair k's contact force on its node and the reaction on its face's nodes (none out of contact).
  void scatterContact(std::size_t k, std::span<double> forces) const;
  // The friction energy pair k's stick spring holds, lost when the pair goes (J).
  [[nodiscard]] double stickEnergy(std::size_t k) const;
  // Puts the pairs (and their forces) in (node, face) order, unless they are.
  void sortPairs();
  // groupStart_ from candidates_ (sorted by node).
  void groupByNode();
  // Per-node values (x, y) of the last surface into per-slot arrays of this one; `present` marks
  // the slots that got one.
  void placeBySlot(std::span<const int> nodes, std::span<const std::array<double, 2>> values,
                   std::vector<double> &bySlot, std::vector<char> &present) const;
  // A surface node's share of its own faces: the tributary length (axisymmetric: ring area) that
  // scales its penalty, and the shortest of them (for the stable step's bound).
  struct NodeShare {
    double tributary = 0.0;                                        // m (axisymmetric: m^2)
    double shortestFace = std::numeric_limits<double>::infinity(); // m
  };
  // Every face's geometry at `positions`, on the solid's threads.
  void computeFaceGeometry(std::span<const double> positions, std::vector<FaceGeometry> &faceGeometry) const;
  // Slot's share from the faces' geometry; `positions` per node, or per slot when `bySlot`.
  [[nodiscard]] NodeShare nodeShare(std::size_t slot, std::span<const FaceGeometry> faceGeometry,
                                    std::span<const double> positions, bool bySlot) const;
  // Every slot's share at `positions` (allocates: for the stable step, not every step).
  [[nodiscard]] std::vector<NodeShare> nodeShares(std::span<const double> positions) const;
  [[nodiscard]] bool facesShareNode(int f, int g) const;
  static constexpr int excluded = -2;     // pairing(): never in contact
  static constexpr int unrestricted = -1; // pairing(): an ordinary pair
  // For a node (slot) and a face: excluded, unrestricted, or the node's own face that shares a
  // node with the face (a crack tip: contact only while the two faces form a closed vee).
  [[nodiscard]] int pairing(int slot, int face) const;
  // Pair k out of contact: no friction state, but it keeps its identity, its pairing restriction
  // and its initial-depth allowance (else a pair leaving a patch's nearest face and coming back
  // would return at full depth).
  void openPair(std::size_t k);
  [[nodiscard]] bool closedVee(int node, int ownFace, int face, std::span<const double> positions) const;
  // Which end (0, 1) of `face` is a twin of `node` (same original mesh node), or -1.
  [[nodiscard]] int twinEnd(int node, int face) const;
  // A pair's restriction and twin end (pairing(), twinEnd()) from the current surface.
  void applyPairing(Candidate &c) const;
  // Whether the node (slot), or one of its own faces, lies along `face` away from its twin end `end`
  // (under 5 degrees): a corner that slid into the face, or the closed sides of one crack.
  [[nodiscard]] bool closedTwinVee(int slot, int face, int end, std::span<const double> positions) const;
  [[nodiscard]] double nodeStiffnessBound(const NodeShare &share) const;
  // Resolves the candidates [begin, end) of one node: updates their state and contact forces.
  void processNode(std::size_t begin, std::size_t end, std::span<const double> positions,
                   std::span<const double> velocities, double dt, Scratch &scratch, NodeTotals &totals);

  ContactParameters parameters_;
  std::vector<Face> faces_;
  std::vector<std::tuple<int, int, int>> facesByNodes_; // (a, b, face index), sorted
  std::vector<int> faceFragment_;
  std::vector<int> originalNode_; // per node, or empty: every node is its own original
  std::size_t nodeCount_ = 0;

  std::vector<int> surfaceNodes_;  // slot -> node id
  std::vector<int> nodeSlot_;      // node id -> slot, -1 off the surface
  std::vector<int> nodeFaceStart_; // CSR: faces of each slot
  std::vector<int> nodeFaces_;
  std::vector<double> searchPositions_;   // per slot, positions at the last search
  std::vector<double> previousPositions_; // per slot, positions at the previous addForces()
  std::vector<char> hasPrevious_;         // per slot
  bool called_ = false;                   // addForces() has run
  bool searchNeeded_ = true;
  std::vector<char> searched_;      // per slot: searchPositions_ holds its last search point
  bool incrementalPending_ = false; // the surface changed since the last search (searchChanges)
  std::vector<int> pendingFaces_;   // faces new since then
  std::vector<int> pendingSlots_;   // slots whose own faces changed, or new on the surface

  SpatialGrid grid_;
  std::vector<Box> boxes_;
  std::vector<Candidate> candidates_;       // sorted by (node, face)
  std::vector<PairForce> pairForces_;       // per candidate
  std::vector<Candidate> newCandidates_;    // search scratch
  std::vector<PairForce> newPairForces_;    // search scratch
  std::vector<Candidate> mergedCandidates_; // search scratch
  std::vector<std::size_t> groupStart_;     // candidates_ offsets where a node's candidates begin (+ end)
  std::vector<Scratch> scratch_;            // per thread
  std::vector<NodeTotals> groupTotals_;     // per node group, summed in group order
  std::vector<FaceGeometry> faceGeometry_;  // per face, at the current call
  bool geometryCurrent_ = false;            // faceGeometry_ is that of the current surface's last call

  double frictionDissipated_ = 0.0;
  double penaltyEnergy_ = 0.0;
  std::size_t activeContacts_ = 0;
  std::size_t searches_ = 0;
  std::size_t partialSearches_ = 0;
};

} // namespace blast::solid
