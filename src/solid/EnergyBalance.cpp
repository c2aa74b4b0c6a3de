#include "blast/solid/EnergyBalance.h"

#include <algorithm>
#include <cmath>

namespace blast::solid {

double EnergyBalance::relativeError() const {
  const double scale = std::max({std::abs(externalWork), std::abs(initial), kinetic + strain + cohesiveStored,
                                 fractureDissipated + frictionDissipated + dampingDissipated + eroded});
  // Below a nanojoule nothing has happened yet (round-off of an unloaded state).
  return scale > 1e-9 ? std::abs(residual()) / scale : 0.0;
}

} // namespace blast::solid
