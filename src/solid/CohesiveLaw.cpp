#include "blast/solid/CohesiveLaw.h"

#include "blast/core/Error.h"

namespace blast::solid {

CohesiveLaw::CohesiveLaw(double tensileStrength, double fractureEnergy, Softening softening)
    : tensileStrength_(tensileStrength), fractureEnergy_(fractureEnergy), softening_(softening) {
  if (!(tensileStrength > 0.0) || !(fractureEnergy > 0.0)) {
    throw Error("cohesive law: tensile strength and fracture energy must be positive");
  }
  if (softening == Softening::Linear) {
    criticalOpening_ = 2.0 * fractureEnergy / tensileStrength; // triangle of area G_f
  } else {
    // Petersson (1981), Lund report TVBM-1006: kink at f_t/3, 0.8 G_f/f_t; end 3.6 G_f/f_t.
    kinkOpening_ = 0.8 * fractureEnergy / tensileStrength;
    kinkTraction_ = tensileStrength / 3.0;
    criticalOpening_ = 3.6 * fractureEnergy / tensileStrength;
  }
}

} // namespace blast::solid
