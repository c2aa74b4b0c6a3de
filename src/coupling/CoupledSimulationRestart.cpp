// The coupled run's state between two macro steps in a restart file (the solid's, the gas's and
// the coupling's own), and the checks that it fits the model.
#include "CoupledLoads.h"
#include "blast/coupling/CoupledSimulation.h"
#include "blast/gas/GasCheckpoint.h"

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace blast::coupling {

namespace {
struct FaceVolume {
  int face = -1;
  double volume = 0.0;
};
} // namespace

void CoupledSimulation::restartGasMethod() {
  integrator_->restartMethod();
}

void CoupledSimulation::saveState(io::RestartWriter &out, const std::string &prefix) const {
  solid_->saveState(out, prefix + ".solid");
  gas::saveGasState(out, prefix + ".gas", *network_, *integrator_);
  out.put(prefix + ".times", std::vector<double>{time_, heldUntil_});
  out.putIntegers(prefix + ".counters",
                  std::vector<std::int64_t>{macroSteps_, stepsPerMacroStep_, loads_->held ? 1 : 0});
  out.putRecords(prefix + ".states", states_);
  out.putRecords(prefix + ".balance", std::vector<InterfaceBalance>{balance_});
  out.put(prefix + ".load_chamber", loads_->chamber);
  out.putRecords(prefix + ".load_face_chamber", loads_->faceChamber);
  out.put(prefix + ".load_face_share", loads_->faceShare);
  out.put(prefix + ".load_face", loads_->face);
  out.putRecords(prefix + ".driven", driven_);
  out.put(prefix + ".volumes", volumes_);
  out.put(prefix + ".pressures", pressures_);
  out.putRecords(prefix + ".wall_work_chamber", wallWork_.chamber);
  out.putRecords(prefix + ".wall_work_crack_face", wallWork_.crackFace);
  std::vector<std::vector<FaceVolume>> lumped;
  std::vector<double> joined;
  for (const auto &cracks : lumped_) {
    auto &list = lumped.emplace_back();
    for (const auto &[face, volume] : cracks.faces()) {
      list.push_back({face, volume});
    }
    joined.push_back(cracks.joined());
  }
  out.putNested(prefix + ".lumped_faces", lumped);
  out.put(prefix + ".lumped_joined", joined);
  out.put(prefix + ".held_volumes", heldVolumes_);
  for (std::size_t c = 0; c < crackChambers_.size(); ++c) {
    if (crackChambers_[c]) {
      crackChambers_[c]->saveState(out, prefix + ".cracks" + std::to_string(c));
    }
  }
}

void CoupledSimulation::restoreState(const io::RestartReader &in, const std::string &prefix) {
  const std::size_t n = couplings_.size();
  const auto times = in.reals(prefix + ".times");
  in.expectCount(prefix + ".times", 2, times.size());
  const auto counters = in.integers(prefix + ".counters");
  in.expectCount(prefix + ".counters", 3, counters.size());
  auto states = in.records<CoupledChamberState>(prefix + ".states");
  in.expectCount(prefix + ".states", n, states.size());
  const auto balance = in.records<InterfaceBalance>(prefix + ".balance");
  in.expectCount(prefix + ".balance", 1, balance.size());
  auto lumped = in.nested<FaceVolume>(prefix + ".lumped_faces");
  in.expectCount(prefix + ".lumped_faces", n, lumped.size());

  solid_->restoreState(in, prefix + ".solid");
  integrator_ = gas::resumeGasState(in, prefix + ".gas", *network_, integratorOptions_);
  time_ = times[0];
  heldUntil_ = times[1];
  macroSteps_ = counters[0];
  stepsPerMacroStep_ = static_cast<int>(counters[1]);
  loads_->held = counters[2] != 0;
  states_ = std::move(states);
  for (std::size_t c = 0; c < n; ++c) {
    // What the pistons' loads were over the last advance follows from their state.
    const bool closing = !couplings_[c].piston.empty() && !states_[c].pistonLeft;
    loads_->pistonLeft[c] = states_[c].pistonLeft ? 1 : 0;
    loads_->loadedBelow[c] = closing ? states_[c].pistonCorner : std::numeric_limits<double>::infinity();
  }
  balance_ = balance.front();
  loads_->chamber = in.reals(prefix + ".load_chamber");
  loads_->faceChamber = in.records<int>(prefix + ".load_face_chamber");
  loads_->faceShare = in.reals(prefix + ".load_face_share");
  loads_->face = in.reals(prefix + ".load_face");
  driven_ = in.records<int>(prefix + ".driven");
  volumes_ = in.reals(prefix + ".volumes");
  pressures_ = in.reals(prefix + ".pressures");
  wallWork_.chamber = in.records<solid::PressureWork>(prefix + ".wall_work_chamber");
  wallWork_.crackFace = in.records<solid::PressureWork>(prefix + ".wall_work_crack_face");
  const auto joined = in.reals(prefix + ".lumped_joined");
  in.expectCount(prefix + ".lumped_joined", n, joined.size());
  for (std::size_t c = 0; c < n; ++c) {
    std::map<int, double> faces;
    for (const auto &[face, volume] : lumped[c]) {
      faces.emplace(face, volume);
    }
    lumped_[c].restore(std::move(faces), joined[c]);
  }
  heldVolumes_ = in.reals(prefix + ".held_volumes");
  in.expectCount(prefix + ".load_chamber", n, loads_->chamber.size());
  in.expectCount(prefix + ".volumes", driven_.size(), volumes_.size());
  in.expectCount(prefix + ".wall_work_chamber", n, wallWork_.chamber.size());
  for (std::size_t c = 0; c < n; ++c) {
    if (crackChambers_[c]) {
      crackChambers_[c]->restoreState(in, prefix + ".cracks" + std::to_string(c));
    }
  }
  in.expectCount(prefix + ".pressures", static_cast<std::size_t>(network_->chamberCount()),
                 pressures_.size());
  in.expectCount(prefix + ".load_face", loads_->faceChamber.size(), loads_->face.size());
  in.expectCount(prefix + ".load_face_share", loads_->faceChamber.size(), loads_->faceShare.size());
  if (!heldVolumes_.empty()) {
    in.expectCount(prefix + ".held_volumes", driven_.size(), heldVolumes_.size());
  }
  for (const int chamber : driven_) {
    if (chamber < 0 || chamber >= network_->chamberCount()) {
      in.fail(prefix + ".driven",
              "names chamber " + std::to_string(chamber) + " of " + std::to_string(network_->chamberCount()));
    }
  }
  for (const int chamber : loads_->faceChamber) {
    if (chamber < -1 || chamber >= network_->chamberCount()) {
      in.fail(prefix + ".load_face_chamber",
              "names chamber " + std::to_string(chamber) + " of " + std::to_string(network_->chamberCount()));
    }
  }
}

} // namespace blast::coupling
