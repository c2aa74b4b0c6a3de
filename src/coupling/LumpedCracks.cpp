#include "blast/coupling/LumpedCracks.h"

#include <utility>

namespace blast::coupling {

void LumpedCracks::update(const CrackGasState &gas, int chamber, std::vector<int> &faceChamber,
                          std::vector<double> &faceShare) {
  std::map<int, double> reached;
  double joined = 0.0;
  for (std::size_t i = 0; i < gas.share.size(); ++i) {
    if (!(gas.share[i] > 0.0) || faceChamber[i] >= 0) {
      continue;
    }
    faceChamber[i] = chamber;
    faceShare[i] = gas.share[i];
    const auto last = faces_.find(static_cast<int>(i));
    const bool known = last != faces_.end();
    const bool kept = known && last->second > 0.0; // a face pressed shut joins anew
    const double volume = kept ? last->second : gas.faceVolume[i];
    joined += kept ? 0.0 : volume - (known ? last->second : 0.0);
    reached.emplace(static_cast<int>(i), volume);
  }
  // A face it lost leaves its volume with the chamber (and the gas in it); one pressed shut has
  // none left.
  for (const auto &[face, volume] : faces_) {
    if (volume < 0.0 && reached.find(face) == reached.end()) {
      joined -= volume;
    }
  }
  faces_ = std::move(reached);
  joined_ += joined;
}

void LumpedCracks::moveWalls(std::span<const double> swept) {
  for (auto &[face, volume] : faces_) {
    // Past zero the face holds no gas (holdsGas), as a crack chamber's does.
    if (static_cast<std::size_t>(face) < swept.size()) {
      volume += swept[static_cast<std::size_t>(face)];
    }
  }
}

bool LumpedCracks::holdsGas(int face) const {
  const auto found = faces_.find(face);
  return found != faces_.end() && found->second > 0.0;
}

double LumpedCracks::volume() const {
  double total = 0.0;
  for (const auto &[face, volume] : faces_) {
    total += volume;
  }
  return total;
}

void LumpedCracks::restore(std::map<int, double> faces, double joined) {
  faces_ = std::move(faces);
  joined_ = joined;
}

} // namespace blast::coupling
