#pragma once
// Cracks as conduits (the paper's Section 3: the gas flows from the borehole into the cracks as a
// non-uniform 1D flow): every crack whose mouth opens on a coupled chamber's boundary becomes a
// chamber of the gas network of its own (the crack's volume inside the effective zone, taken from
// the solid) joined to the chamber by a conduit through the crack (inlet = the mouth's aperture,
// outlet = the crack's mean aperture, both x the thickness; length = half the reached crack, the
// way to its volume's centre; D = 2 w, Eq. 22 for a slit). A crack that leaves the zone vents its
// chamber to the atmosphere through a slit of its aperture there. The faces a crack's gas reaches
// carry that crack chamber's pressure. Cracks are recognised over time by their failed edges
// (stable ids): a crack keeps its chamber as it grows; cracks that merge keep theirs and are
// linked; a crack whose mouth closes keeps a leak of the floor volume's aperture, through which
// its gas returns. New crack chambers start with the atmosphere's state (booked as gas added by
// the network's growth) and are added while the run goes on.
#include "blast/coupling/BoundaryPart.h"
#include "blast/coupling/EffectiveZone.h"
#include "blast/gas/ChamberNetwork.h"
#include "blast/io/RestartFile.h"
#include "blast/solid/CrackNetwork.h"
#include "blast/solid/SolidModel.h"

#include <array>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace blast::coupling {

// A conduit through a crack (a mouth, a vent, a link between crack chambers): it takes the coarse
// real-gas table, blended between the shared tables of a grid of ratio 1.2 in f L / D (its f L / D
// changes at every update: gas::CharacteristicResolution::gridStep), and its flow is laminar near
// equilibrium (gas::kCrackLinearFlowDeficit).
[[nodiscard]] gas::ConduitSpec crackConduit(std::string name, int from, int to,
                                            const gas::ConduitGeometry &geometry);

struct CrackChamber {
  int chamber = -1;   // in the gas network
  int conduit = -1;   // from the coupled chamber into the crack
  int vent = -1;      // from the crack to the atmosphere, or -1
  int mouthEdge = -1; // failed edge of the face the crack entered by
  // m^3, the gas's volume: the floor volume plus the sum of its faces' volumes. A face joins with
  // the space between its sides; from then on it changes by the volume its walls sweep under the
  // gas pressure (moveWalls), so that the gas gives its walls exactly the work P dV.
  double volume = 0.0;
  double faceVolume = 0.0; // m^3, the faces' sum (with the retained volume)
  double retained = 0.0;   // m^3 of faces it reached and lost since: it keeps their volume
  // m^3 the last update added at once (faces the gas reached, already open: a free expansion
  // without work on the walls); included in `volume`.
  double joined = 0.0;
  double length = 0.0;               // m, reached
  double longest = 0.0;              // m, the longest reach so far
  double mouth = 0.0;                // m, aperture at the mouth
  double aperture = 0.0;             // m, mean over the reached faces
  double ventAperture = 0.0;         // m, where the crack leaves the zone (0: inside or shut there)
  bool open = false;                 // the conduit from the chamber is open
  bool ventOpen = false;             // the vent is open
  gas::ConduitGeometry geometry;     // last geometry given to the conduit
  gas::ConduitGeometry ventGeometry; // and to the vent
};

class CrackChambers {
public:
  // `floorVolume`: the volume a crack chamber has beyond its faces' (a closed crack still holds a
  // little gas, which the conduit then returns to the chamber), m^3.
  // `part`: the part of the boundary whose cracks this chamber feeds (by the crack's mouth).
  // `ventRamp`: the crack length beyond the zone over which a vent opens to its full area (m, 0:
  // at once; see ventOpening).
  CrackChambers(int chamber, int chamberGroup, BoundaryPart part, int atmosphere, EffectiveZone zone,
                double ventRamp, double friction, double floorVolume, double updateTolerance);

  // Reads the cracks, adds chambers and conduits for new ones (at time t), joins the faces the
  // gas now reaches and drops those it lost, and updates the conduits' geometry. `faceChamber`
  // (per crack face of `cracks`, the network chamber whose pressure loads it, -1 none) is filled
  // for this chamber's cracks; a face set there already, or in `claimed` (the same at the last
  // update, may be empty), belongs to another part's gas and is not taken. `faceShare` (per crack
  // face, the same size) gets the share of each face taken that lies in the effective zone: the
  // gas fills and loads only that share (a face across the zone's boundary is clipped there).
  // `gaps`: crackEndGaps(cracks), shared by every part's update.
  void update(const solid::SolidModel &solid, const solid::CrackNetwork &cracks,
              std::span<const std::array<double, 2>> gaps, gas::ChamberNetwork &network, double t,
              std::span<const int> claimed, std::vector<int> &faceChamber, std::vector<double> &faceShare);
  // The walls of the reached faces moved: `sweptVolume` (m^3, by failed-edge id CrackFace::edge)
  // is the volume each face's sides swept under the gas pressure (the work the solid took from
  // it divided by that pressure).
  // A face's volume may fall below zero over the step in which its sides meet (the gas takes the
  // whole volume they swept); it then holds no gas until an update joins it anew.
  void moveWalls(std::span<const double> sweptVolume);
  // Whether the gas fills the face of this failed-edge id (reached, with a positive volume): only
  // such faces carry its pressure.
  [[nodiscard]] bool holdsGas(int edge) const;

  [[nodiscard]] const std::vector<CrackChamber> &chambers() const { return chambers_; }
  [[nodiscard]] double totalVolume() const;
  [[nodiscard]] double reachedLength() const;
  [[nodiscard]] int openCracks() const;
  [[nodiscard]] double ventArea() const;

  // What update() keeps from one call to the next, for a restart file (entries "<prefix>.*").
  void saveState(io::RestartWriter &out, const std::string &prefix) const;
  void restoreState(const io::RestartReader &in, const std::string &prefix);

private:
  [[nodiscard]] double gasVolume(double faceVolume) const;
  void setGeometry(gas::ChamberNetwork &network, int conduit, const gas::ConduitGeometry &geometry,
                   gas::ConduitGeometry &last, bool &open, bool wantOpen) const;

  int chamber_;
  int group_;
  BoundaryPart part_;
  int atmosphere_;
  EffectiveZone zone_;
  double ventRamp_;
  double friction_;
  double floorVolume_;
  double tolerance_;
  std::vector<CrackChamber> chambers_;
  std::vector<int> owner_; // by failed-edge id: index into chambers_, or -1
  struct Counted {
    int owner = -1;      // index into chambers_; -1: not reached
    double volume = 0.0; // m^3 at the last update
  };
  std::vector<Counted> counted_;  // by failed-edge id: the faces the gas reached at the last update
  std::vector<int> countedEdges_; // their ids
  // update()'s scratch: the face of each failed-edge id, the next `counted_` (all default), and
  // per mesh node within one crack the first owner whose face touches it and that face
  // (all {-1, -1}; `met_` lists those set).
  std::vector<int> faceOfEdge_;
  std::vector<Counted> countedNext_;
  std::vector<std::pair<int, int>> meeting_;
  std::vector<std::size_t> met_;
  struct Link {
    int conduit = -1;
    bool open = false;
    gas::ConduitGeometry geometry;
  };
  // The conduits between chambers (indices into chambers_) that a merge of their cracks joined.
  std::map<std::pair<int, int>, Link> links_;
};

} // namespace blast::coupling
