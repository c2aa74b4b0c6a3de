#include "blast/solid/CrackNetwork.h"

#include <algorithm>
#include <cmath>

namespace blast::solid {

bool Crack::touches(int group) const {
  return std::find(boundaries.begin(), boundaries.end(), group) != boundaries.end();
}

double CrackNetwork::totalLength() const {
  double total = 0.0;
  for (const auto &crack : cracks) {
    total += crack.length;
  }
  return total;
}

void measureCracks(CrackNetwork &network, std::span<const double> positions,
                   std::span<const CrackFaceState> state) {
  const double *x = positions.data();
  for (std::size_t i = 0; i < network.faces.size(); ++i) {
    CrackFace &out = network.faces[i];
    double tx = (x[2 * out.sideA[1]] - x[2 * out.sideA[0]]) + (x[2 * out.sideB[1]] - x[2 * out.sideB[0]]);
    double ty = (x[2 * out.sideA[1] + 1] - x[2 * out.sideA[0] + 1]) +
                (x[2 * out.sideB[1] + 1] - x[2 * out.sideB[0] + 1]);
    const double twice = std::hypot(tx, ty);
    out.length = 0.5 * twice;
    tx /= twice;
    ty /= twice;
    out.opening = {};
    out.sliding = {};
    for (int k = 0; k < 2 && !state[i].shut; ++k) {
      const int p = out.sideA[k], q = out.sideB[k];
      const double gx = x[2 * q] - x[2 * p], gy = x[2 * q + 1] - x[2 * p + 1];
      out.opening[k] = gx * ty - gy * tx;
      out.sliding[k] = gx * tx + gy * ty;
    }
    out.separated = state[i].separated;
    out.damage = state[i].damage;
  }
  for (auto &crack : network.cracks) {
    crack.length = 0.0;
    crack.area = 0.0;
    crack.meanOpening = 0.0;
    for (int i : crack.faces) {
      const auto &f = network.faces[static_cast<std::size_t>(i)];
      crack.length += f.length;
      crack.area += f.length * 0.5 * (std::max(f.opening[0], 0.0) + std::max(f.opening[1], 0.0));
      crack.meanOpening += f.length * 0.5 * (f.opening[0] + f.opening[1]);
    }
    crack.meanOpening = crack.length > 0.0 ? crack.meanOpening / crack.length : 0.0;
  }
}

} // namespace blast::solid
