#pragma once
// The cracks a chamber's gas fills at the chamber's own pressure (`cracks: lumped`): which faces it
// holds and the volume of each, the sum that joins the chamber's volume. A face the gas reaches
// joins with the space between its sides (a free expansion); afterwards its volume moves with what
// its walls sweep under the gas (so the gas's P dV stays the loads' work), and one swept shut (<= 0)
// holds no gas until the gas reaches it again. A face the gas no longer reaches leaves its volume,
// and the gas in it, with the chamber.
#include "blast/coupling/CrackGas.h"

#include <map>
#include <span>
#include <vector>

namespace blast::coupling {

class LumpedCracks {
public:
  // The faces `gas` reaches that no other chamber claimed (faceChamber[i] < 0) become this
  // chamber's: claimed in faceChamber and faceShare. Adds what they bring to joined().
  void update(const CrackGasState &gas, int chamber, std::vector<int> &faceChamber,
              std::vector<double> &faceShare);
  // Moves each held face's volume by what its walls swept (m^3, per CrackNetwork face).
  void moveWalls(std::span<const double> swept);

  [[nodiscard]] bool holdsGas(int face) const;
  [[nodiscard]] double volume() const; // m^3 of the faces held
  // Volume joined (+) or left (-) by the updates since the last resetJoined(), m^3.
  [[nodiscard]] double joined() const { return joined_; }
  void resetJoined() { joined_ = 0.0; }

  // For restart files: each face's volume, and joined().
  [[nodiscard]] const std::map<int, double> &faces() const { return faces_; }
  void restore(std::map<int, double> faces, double joined);

private:
  std::map<int, double> faces_; // CrackNetwork face -> its volume (m^3)
  double joined_ = 0.0;
};

} // namespace blast::coupling
