#pragma once
// The pressures a CoupledSimulation puts on the solid (its private state, shared by its sources).
#include "blast/coupling/CoupledSimulation.h"

#include <vector>

namespace blast::coupling {

struct CoupledSimulation::Loads {
  std::vector<double> chamber;  // Pa, on each coupled chamber's boundary
  std::vector<int> faceChamber; // per crack face: the network chamber whose gas fills it, or -1
  // Per crack face: the share of it in the effective zone, which the gas fills and loads (the
  // volume its walls sweep counts by the same share, so that P dV stays the loads' work).
  std::vector<double> faceShare;
  std::vector<double> face; // Pa, per crack face
  bool held = false;        // ref. [15]'s held pressure: on the whole boundary, front or not
  // Per coupled chamber: the height (y) its boundary is loaded up to (a piston's corner; +inf).
  std::vector<double> loadedBelow;
  std::vector<char> pistonLeft; // its piston no longer closes it
};

} // namespace blast::coupling
