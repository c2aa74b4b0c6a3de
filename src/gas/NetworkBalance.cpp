#include "blast/gas/NetworkBalance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blast::gas {

double NetworkBalance::massError() const {
  const double scale = std::max(initialMass + detonatedMass + addedMass, std::numeric_limits<double>::min());
  return std::fabs(gasMass - expectedMass()) / scale;
}

double NetworkBalance::energyError() const {
  const double scale = std::max(std::fabs(initialEnergy) + std::fabs(detonatedEnergy) +
                                    std::fabs(addedEnergy) + std::fabs(work),
                                std::numeric_limits<double>::min());
  return std::fabs(gasEnergy - expectedEnergy()) / scale;
}

} // namespace blast::gas
