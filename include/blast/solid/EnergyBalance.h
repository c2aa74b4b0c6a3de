#pragma once
// Energies of the solid (J; per metre of thickness in plane strain, total in axisymmetric) and
// their balance: kinetic + strain + cohesive stored + penalty stored + fracture dissipated +
// friction dissipated + damping dissipated + eroded - external work - gravity work = initial total.
namespace blast::solid {

struct EnergyBalance {
  double kinetic = 0.0;
  double strain = 0.0;
  double cohesiveStored = 0.0;     // elastic energy in cohesive springs (recoverable)
  double contactStored = 0.0;      // contact penalty energy now
  double fractureDissipated = 0.0; // cohesive softening
  double frictionDissipated = 0.0;
  double dampingDissipated = 0.0;
  double eroded = 0.0;       // energy that left with eroded debris (its kinetic, strain and stored energy)
  double externalWork = 0.0; // loads, prescribed velocities and gravity
  double initial = 0.0;      // kinetic + strain at the start

  // Current total minus the initial total minus the work done on the solid.
  [[nodiscard]] double residual() const {
    return kinetic + strain + cohesiveStored + contactStored + fractureDissipated + frictionDissipated +
           dampingDissipated + eroded - externalWork - initial;
  }
  // |residual| relative to the largest energy exchanged (0 when nothing happened).
  [[nodiscard]] double relativeError() const;
};

} // namespace blast::solid
