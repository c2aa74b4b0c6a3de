#pragma once
// Traction-separation law of an extrinsic cohesive crack (Camacho & Ortiz 1996, Int. J. Solids
// Struct. 33: 2899): traction starts at the tensile strength f_t and softens to zero at the
// critical opening; the area under the curve is the fracture energy G_f (paper Table 3). Bilinear
// softening after Petersson (1981): kink at (0.8 G_f/f_t, f_t/3), zero at 3.6 G_f/f_t. Unloading
// and reloading go linearly through the origin. A very stiff initial branch up to `initialOpening`
// (penalty) keeps the zipped faces together; it costs f_t * initialOpening / 2 of G_f.
#include <algorithm>

namespace blast::solid {

enum class Softening { Linear, Bilinear };

class CohesiveLaw {
public:
  CohesiveLaw(double tensileStrength, double fractureEnergy, Softening softening);

  // Envelope traction at effective opening delta (Pa), zero beyond the critical opening.
  [[nodiscard]] double envelope(double delta) const;
  // Energy per unit area under the envelope from 0 to delta (J/m^2).
  [[nodiscard]] double envelopeWork(double delta) const;
  [[nodiscard]] double criticalOpening() const { return criticalOpening_; }
  [[nodiscard]] double tensileStrength() const { return tensileStrength_; }
  [[nodiscard]] double fractureEnergy() const { return fractureEnergy_; }
  [[nodiscard]] Softening softening() const { return softening_; }

  struct Response {
    double traction = 0.0;         // Pa, magnitude along the effective opening
    double stiffness = 0.0;        // secant stiffness traction/opening, Pa/m
    double storedEnergy = 0.0;     // recoverable J/m^2
    double dissipatedEnergy = 0.0; // J/m^2 dissipated up to the history maximum
  };
  // Response at effective opening `delta` given the history maximum `maxOpening` (already
  // updated to include delta) and the initial penalty branch end `initialOpening`.
  [[nodiscard]] Response respond(double delta, double maxOpening, double initialOpening) const;
  // What respond() takes of the initial branch alone, for a caller that keeps it per interface.
  struct InitialBranch {
    double opening = 0.0;
    double envelopeWork = 0.0; // envelopeWork(opening)
    double storedWork = 0.0;   // envelope(opening) x opening / 2
  };
  [[nodiscard]] InitialBranch initialBranch(double initialOpening) const {
    return {initialOpening, envelopeWork(initialOpening), 0.5 * envelope(initialOpening) * initialOpening};
  }
  [[nodiscard]] Response respond(double delta, double maxOpening, const InitialBranch &initial) const;

private:
  double tensileStrength_;
  double fractureEnergy_;
  Softening softening_;
  double criticalOpening_;
  double kinkOpening_ = 0.0;
  double kinkTraction_ = 0.0;
};

// Inline: the cohesive faces call these at every step for each end whose opening grows.
inline double CohesiveLaw::envelope(double delta) const {
  if (delta >= criticalOpening_) {
    return 0.0;
  }
  delta = std::max(delta, 0.0);
  if (softening_ == Softening::Linear) {
    return tensileStrength_ * (1.0 - delta / criticalOpening_);
  }
  if (delta < kinkOpening_) {
    return tensileStrength_ + (kinkTraction_ - tensileStrength_) * delta / kinkOpening_;
  }
  return kinkTraction_ * (criticalOpening_ - delta) / (criticalOpening_ - kinkOpening_);
}

inline double CohesiveLaw::envelopeWork(double delta) const {
  delta = std::clamp(delta, 0.0, criticalOpening_);
  if (softening_ == Softening::Linear || delta < kinkOpening_) {
    return 0.5 * (tensileStrength_ + envelope(delta)) * delta;
  }
  const double first = 0.5 * (tensileStrength_ + kinkTraction_) * kinkOpening_;
  return first + 0.5 * (kinkTraction_ + envelope(delta)) * (delta - kinkOpening_);
}

inline CohesiveLaw::Response CohesiveLaw::respond(double delta, double maxOpening,
                                                  double initialOpening) const {
  return respond(delta, maxOpening, initialBranch(initialOpening));
}

inline CohesiveLaw::Response CohesiveLaw::respond(double delta, double maxOpening,
                                                  const InitialBranch &initial) const {
  Response r;
  const double reached = std::max(maxOpening, initial.opening);
  const double loadingWork = envelopeWork(reached) - initial.envelopeWork + initial.storedWork;
  if (reached >= criticalOpening_) {
    r.dissipatedEnergy = loadingWork;
    return r;
  }
  const double peak = envelope(reached);
  r.stiffness = peak / reached;
  const double d = std::clamp(delta, 0.0, reached);
  r.traction = r.stiffness * d;
  r.storedEnergy = 0.5 * r.stiffness * d * d;
  r.dissipatedEnergy = loadingWork - 0.5 * peak * reached;
  return r;
}

} // namespace blast::solid
