#pragma once
// Which cracks the gas of a chamber reaches, and what it does there (the effective-zone model of
// the paper, Section 1 and 4.3): a crack whose mouth is open on the chamber's boundary fills with
// the chamber's gas up to the effective zone's boundary; the gas pressure loads the faces it
// fills, and their volume adds to the chamber's. A crack that runs out of the zone vents the gas
// to the atmosphere through the crack: a slit of the crack's aperture where it leaves the zone,
// as long as the path inside the zone, hydraulic diameter D = 2 w (Eq. 22 for a slit).
//
// The gas in the reached cracks is taken at the chamber's pressure (lumped): the crack volume is
// small and the gas there follows the chamber within the time the flow takes to cross it.
#include "blast/coupling/BoundaryPart.h"
#include "blast/coupling/EffectiveZone.h"
#include "blast/solid/CrackNetwork.h"
#include "blast/solid/SolidModel.h"

#include <vector>

namespace blast::coupling {

struct CrackVent {
  double area = 0.0;     // m^2, aperture x thickness (axisymmetric: x 2 pi r) summed over the cracks
  double aperture = 0.0; // m, the widest venting crack's aperture at the zone boundary
  double length = 0.0;   // m, the longest path from the chamber to the zone boundary
  int cracks = 0;        // venting cracks
};

struct CrackGasState {
  std::vector<double> share;      // per CrackNetwork face: the share of it the chamber's gas reaches and
                                  // loads (in the zone; 0: not reached)
  std::vector<double> faceVolume; // per CrackNetwork face: m^3 between its sides (reached share)
  double volume = 0.0;            // m^3 of the reached crack space inside the zone
  double length = 0.0;            // m, reached crack length
  int cracks = 0;                 // cracks reached from the chamber
  CrackVent vent;
};

// The cracks of `network` reached from boundary group `chamberGroup` (whose mouth lies in `part`)
// within `zone` (faces across its boundary clipped there: faceInZone); a vent opens over `ventRamp`
// (m) of crack beyond the zone (ventOpening). `gaps`: crackEndGaps(network).
[[nodiscard]] CrackGasState crackGas(const solid::SolidModel &solid, const solid::CrackNetwork &network,
                                     std::span<const std::array<double, 2>> gaps, int chamberGroup,
                                     const BoundaryPart &part, const EffectiveZone &zone, double ventRamp);

} // namespace blast::coupling
