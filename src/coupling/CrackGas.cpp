#include "blast/coupling/CrackGas.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace blast::coupling {

CrackGasState crackGas(const solid::SolidModel &solid, const solid::CrackNetwork &network,
                       std::span<const std::array<double, 2>> gaps, int chamberGroup,
                       const BoundaryPart &part, const EffectiveZone &zone, double ventRamp) {
  requireEndGaps(network, gaps);
  CrackGasState state;
  state.faceVolume.assign(network.faces.size(), 0.0);
  state.share.assign(network.faces.size(), 0.0);
  const auto x = solid.positions();
  const bool axisymmetric = solid.settings().analysis == solid::Analysis::Axisymmetric;
  const double thickness = solid.settings().thickness;
  // Out-of-plane measure of a slit at radius r.
  const auto width = [&](double r) { return axisymmetric ? 2.0 * std::numbers::pi * r : thickness; };
  for (const auto &crack : network.cracks) {
    if (!crack.touches(chamberGroup) || crack.orderedFaces.empty()) {
      continue;
    }
    // Gas enters only through an open mouth.
    const auto &mouth = network.faces[crack.orderedFaces.front()];
    if (std::max(mouth.opening[0], mouth.opening[1]) <= 0.0) {
      continue;
    }
    const double mouthX = 0.5 * (x[2 * mouth.sideA[0]] + x[2 * mouth.sideA[1]]);
    const double mouthY = 0.5 * (x[2 * mouth.sideA[0] + 1] + x[2 * mouth.sideA[1] + 1]);
    if (!part.contains(mouthX, mouthY)) {
      continue;
    }
    ++state.cracks;
    double inside = 0.0;
    double outside = 0.0;
    bool vents = false;
    double ventAperture = 0.0;
    double ventWidth = 0.0;
    for (int i : crack.orderedFaces) {
      const auto &face = network.faces[i];
      const auto in = faceInZone(zone, face, x, gaps[static_cast<std::size_t>(i)]);
      const double aperture = 0.5 * (std::max(face.opening[0], 0.0) + std::max(face.opening[1], 0.0));
      outside += (1.0 - in.share) * face.length;
      if (in.share < 1.0 && !vents) {
        // The first face out of the zone (in hop order from the chamber) sets the vent's aperture.
        vents = true;
        ventAperture = in.crosses ? in.edgeAperture : aperture;
        ventWidth = width(in.crosses ? in.edgeX : in.middleX);
      }
      if (!(in.share > 0.0)) {
        continue;
      }
      state.share[i] = in.share;
      inside += in.share * face.length;
      state.faceVolume[i] = aperture * in.share * face.length * width(in.middleX);
      state.volume += state.faceVolume[i];
    }
    state.length += inside;
    const double ventShare = ventOpening(outside, ventRamp); // of the area, not the aperture
    if (vents && ventAperture > 0.0 && ventShare > 0.0) {
      ++state.vent.cracks;
      state.vent.area += ventShare * ventAperture * ventWidth;
      state.vent.aperture = std::max(state.vent.aperture, ventAperture);
      state.vent.length = std::max(state.vent.length, inside);
    }
  }
  return state;
}

} // namespace blast::coupling
