#include "blast/coupling/CoupledSimulation.h"

#include "CoupledLoads.h"
#include "blast/core/Error.h"
#include "blast/core/NumberText.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace blast::coupling {
namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point from) {
  return std::chrono::duration<double>(Clock::now() - from).count();
}
// The smallest volume of a crack chamber, relative to its coupled chamber's initial enclosure. The
// gas in a crack is a spring on the crack's faces of stiffness ~ gamma P A^2 / V that the explicit
// splitting sees once per macro step: a crack chamber of volume V is stable while
// sqrt(gamma P A^2 / (V m)) x macro step < 2 (m the mass of the face's nodes). At Example 3's GPa
// pressures and centimetre faces that needs V >~ 1e-7 m^3; 1e-4 of the borehole (5e-7 m^3) keeps a
// margin of 6 and holds ~1e-4 of the gas.
constexpr double kCrackFloorShare = 1e-4;
} // namespace

CoupledSimulation::CoupledSimulation(std::unique_ptr<solid::SolidModel> solid,
                                     std::unique_ptr<gas::ChamberNetwork> network,
                                     const gas::IntegratorOptions &integrator,
                                     std::vector<ChamberCoupling> chambers, CouplingSettings settings)
    : solid_(std::move(solid)), network_(std::move(network)), couplings_(std::move(chambers)),
      settings_(settings), loads_(std::make_shared<Loads>()) {
  if (!solid_ || !network_) {
    throw Error("coupling: needs a solid and a gas network");
  }
  if (couplings_.empty()) {
    throw Error("coupling: no chamber is coupled to the solid");
  }
  settings_.solidStepsPerMacroStep = std::max(1, settings_.solidStepsPerMacroStep);
  settings_.maxSolidStepsPerMacroStep =
      std::max(settings_.solidStepsPerMacroStep, settings_.maxSolidStepsPerMacroStep);
  if (!(settings_.macroStepPressureChange > 0.0)) {
    throw Error("coupling: the pressure change that sets the macro step must be positive");
  }
  stepsPerMacroStep_ = settings_.solidStepsPerMacroStep;
  settings_.crackUpdateInterval = std::max(1, settings_.crackUpdateInterval);
  const std::size_t n = couplings_.size();
  states_.resize(n);
  crackChambers_.resize(n);
  lumped_.resize(n);
  ownedFaces_.resize(n);
  loads_->chamber.assign(n, 0.0);
  loads_->loadedBelow.assign(n, std::numeric_limits<double>::infinity());
  loads_->pistonLeft.assign(n, 0);
  for (std::size_t c = 0; c < n; ++c) {
    auto &coupling = couplings_[c];
    if (coupling.chamber < 0 || coupling.chamber >= network_->chamberCount()) {
      throw Error("coupling: chamber index out of range");
    }
    for (std::size_t d = 0; d < c; ++d) {
      if (couplings_[d].chamber == coupling.chamber) {
        throw Error("coupling: chamber '" + network_->chamber(coupling.chamber).name + "' is coupled twice");
      }
    }
    enclosures_.emplace_back(*solid_, coupling.boundary, coupling.part, coupling.piston);
    const std::size_t faces = solid_->boundaryFaces(coupling.boundary).size();
    for (std::size_t k = 0; k < faces; ++k) {
      if (enclosures_.back().ownsFace(k)) {
        ownedFaces_[c].push_back(static_cast<int>(k));
      }
    }
    if (coupling.atmosphere >= 0 && (coupling.atmosphere >= network_->chamberCount() ||
                                     !network_->chamber(coupling.atmosphere).reservoir)) {
      throw Error("coupling: the cracks of chamber '" + network_->chamber(coupling.chamber).name +
                  "' must vent to a reservoir");
    }
    if (coupling.atmosphere >= 0 && coupling.cracks == CrackFlow::lumped) {
      // Closed until a crack leaves the zone.
      states_[c].ventConduit = network_->addConduit(
          crackConduit(network_->chamber(coupling.chamber).name + "_crack_vent", coupling.chamber,
                       coupling.atmosphere, {0.0, 0.0, 1.0, 0.0, coupling.crackFriction}));
      network_->setConduitOpen(states_[c].ventConduit, false);
    }
    driven_.push_back(coupling.chamber);
  }
  // One pressure load per boundary; each face carries the pressure of the chamber whose part owns it.
  for (std::size_t c = 0; c < n; ++c) {
    const std::string &boundary = couplings_[c].boundary;
    bool first = true;
    for (std::size_t d = 0; d < c; ++d) {
      first = first && couplings_[d].boundary != boundary;
    }
    if (!first) {
      continue;
    }
    const auto faces = solid_->boundaryFaces(boundary);
    const auto reference = solid_->referencePositions();
    std::vector<int> owner(faces.size(), -1);
    std::vector<double> along(faces.size(), 0.0);  // reference midpoint on the front's axis
    std::vector<double> height(faces.size(), 0.0); // reference midpoint's y (behind a piston)
    for (std::size_t d = c; d < n; ++d) {
      if (couplings_[d].boundary != boundary) {
        continue;
      }
      for (std::size_t k = 0; k < owner.size(); ++k) {
        if (enclosures_[d].ownsFace(k)) {
          if (owner[k] >= 0) {
            throw Error("coupling: the parts of boundary '" + boundary + "' overlap");
          }
          owner[k] = static_cast<int>(d);
          height[k] = 0.5 * (reference[2 * faces[k][0] + 1] + reference[2 * faces[k][1] + 1]);
          const int axis = couplings_[d].front.axis;
          if (axis >= 0) {
            along[k] = 0.5 * (reference[2 * faces[k][0] + axis] + reference[2 * faces[k][1] + axis]);
          }
        }
      }
    }
    std::vector<DetonationFront> fronts;
    for (const auto &coupling : couplings_) {
      fronts.push_back(coupling.front);
    }
    solid_->addPressure(
        {boundary, [loads = loads_, owner = std::move(owner), along = std::move(along),
                    height = std::move(height), fronts = std::move(fronts)](double t, int face) {
           const auto k = static_cast<std::size_t>(face);
           const int chamber = owner[k];
           if (chamber < 0) {
             return 0.0;
           }
           const auto owning = static_cast<std::size_t>(chamber);
           if ((!loads->held && !fronts[owning].reached(along[k], t)) ||
               height[k] > loads->loadedBelow[owning]) {
             return 0.0;
           }
           return loads->chamber[owning];
         }});
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (!couplings_[c].piston.empty()) {
      solid_->addPressure({couplings_[c].piston, [loads = loads_, c](double /*t*/, int /*face*/) {
                             return loads->pistonLeft[c] != 0 ? 0.0 : loads->chamber[c];
                           }});
    }
  }
  solid_->setCrackPressure([loads = loads_](double /*t*/, int face) {
    const auto i = static_cast<std::size_t>(face);
    return i < loads->face.size() ? loads->face[i] : 0.0;
  });

  // A crack's gas enters at a chamber's wall: its faces are ordered from there.
  std::vector<int> origins;
  for (const auto &enclosure : enclosures_) {
    origins.push_back(enclosure.group());
  }
  solid_->setCrackOrigins(std::move(origins));
  measureEnclosures();
  for (std::size_t c = 0; c < n; ++c) {
    volumes_.push_back(states_[c].holeVolume);
    if (!(volumes_[c] > 0.0)) {
      throw Error("coupling: the boundary '" + couplings_[c].boundary + "' of chamber '" +
                  network_->chamber(couplings_[c].chamber).name + "' encloses no volume");
    }
  }
  for (std::size_t c = 0; c < n; ++c) {
    // Throws unless the chamber takes its volume from outside.
    network_->setInitialVolume(couplings_[c].chamber, volumes_[c]);
    network_->setExternalVolume(couplings_[c].chamber, 0.0, volumes_[c], 0.0);
    if (couplings_[c].cracks == CrackFlow::conduits) {
      crackChambers_[c] = std::make_unique<CrackChambers>(
          couplings_[c].chamber, enclosures_[c].group(), couplings_[c].part, couplings_[c].atmosphere,
          couplings_[c].zone, couplings_[c].ventRamp, couplings_[c].crackFriction,
          kCrackFloorShare * volumes_[c], settings_.ventUpdateTolerance);
    }
  }
  if (settings_.loading == Loading::held) {
    const auto &detonations = network_->detonations();
    heldUntil_ = settings_.heldUntil >= 0.0 ? settings_.heldUntil
                                            : (detonations.empty() ? 0.0 : detonations.back().time);
    heldVolumes_ = volumes_;
  }
  wallWork_ = wallWork();
  integratorOptions_ = integrator;
  integrator_ = std::make_unique<gas::NetworkIntegrator>(*network_, integrator);
  time_ = integrator_->time();
  loadSolid();
}

CoupledSimulation::~CoupledSimulation() = default;

std::span<const double> CoupledSimulation::gasState() const {
  return integrator_->state();
}

std::span<const double> CoupledSimulation::crackFacePressures() const {
  return loads_->face;
}

bool CoupledSimulation::holding(double t) const {
  return settings_.loading == Loading::held && t < heldUntil_ * (1.0 - 1e-12);
}

void CoupledSimulation::releasePistons() {
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    auto &state = states_[c];
    if (couplings_[c].piston.empty() || state.pistonLeft) {
      continue;
    }
    state.pistonCorner = enclosures_[c].pistonCorner(*solid_);
    if (state.pistonCorner >= enclosures_[c].openEnd(*solid_)) {
      state.pistonLeft = true;
      loads_->pistonLeft[c] = 1;
      loads_->loadedBelow[c] = std::numeric_limits<double>::infinity();
      if (!couplings_[c].pistonEvent.empty()) {
        network_->fireEvent(couplings_[c].pistonEvent);
      }
    }
  }
}

void CoupledSimulation::readGas() {
  const auto chambers = network_->chamberStates(time_, integrator_->state());
  pressures_.resize(chambers.size());
  for (std::size_t i = 0; i < chambers.size(); ++i) {
    pressures_[i] = chambers[i].pressure;
  }
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    auto &state = states_[c];
    state.pressure = pressures_[static_cast<std::size_t>(couplings_[c].chamber)];
    if (crackChambers_[c]) {
      state.crackGasMass = 0.0;
      for (const auto &crack : crackChambers_[c]->chambers()) {
        state.crackGasMass += chambers[static_cast<std::size_t>(crack.chamber)].mass;
      }
    }
  }
}

void CoupledSimulation::loadSolid() {
  readGas();
  const bool held = holding(time_);
  loads_->held = held;
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    loads_->chamber[c] = held ? settings_.heldPressure : states_[c].pressure;
    states_[c].load = loads_->chamber[c];
    if (!couplings_[c].piston.empty() && !states_[c].pistonLeft) {
      states_[c].pistonCorner = enclosures_[c].pistonCorner(*solid_);
      loads_->loadedBelow[c] = states_[c].pistonCorner;
    }
  }
  loads_->face.assign(loads_->faceChamber.size(), 0.0);
  for (std::size_t i = 0; i < loads_->faceChamber.size(); ++i) {
    const int chamber = loads_->faceChamber[i];
    // While the pressure is held, the gas is not in the cracks (ref. [15]'s algorithm).
    if (chamber >= 0 && !held && faceHoldsGas(static_cast<int>(i))) {
      loads_->face[i] = loads_->faceShare[i] * pressures_[static_cast<std::size_t>(chamber)];
    }
  }
  // The solid carries these pressures over the whole of its next advance.
  solid_->reloadPressures();
}

bool CoupledSimulation::faceHoldsGas(int face) const {
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    if (crackChambers_[c] && crackChambers_[c]->holdsGas(face)) {
      return true;
    }
    if (lumped_[c].holdsGas(face)) {
      return true;
    }
  }
  return false;
}

void CoupledSimulation::updateCracks(double t) {
  const bool anyCracks = std::any_of(couplings_.begin(), couplings_.end(),
                                     [](const auto &c) { return c.cracks != CrackFlow::none; });
  if (!anyCracks || solid_->failedEdgeCount() == 0) {
    return;
  }
  const auto &cracks = solid_->crackNetwork();
  const auto gaps = crackEndGaps(cracks);
  const std::vector<int> claimed = std::move(loads_->faceChamber);
  loads_->faceChamber.assign(cracks.faces.size(), -1);
  loads_->faceShare.assign(cracks.faces.size(), 0.0);
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    const auto &coupling = couplings_[c];
    auto &state = states_[c];
    if (coupling.cracks == CrackFlow::conduits) {
      auto &chambers = *crackChambers_[c];
      chambers.update(*solid_, cracks, gaps, *network_, t, claimed, loads_->faceChamber, loads_->faceShare);
      state.crackVolume = chambers.totalVolume();
      state.crackLength = chambers.reachedLength();
      state.cracks = chambers.openCracks();
      state.crackChambers = static_cast<int>(chambers.chambers().size());
      state.vent.area = chambers.ventArea();
      continue;
    }
    if (coupling.cracks == CrackFlow::none) {
      continue;
    }
    const auto gas = crackGas(*solid_, cracks, gaps, enclosures_[c].group(), coupling.part, coupling.zone,
                              coupling.ventRamp);
    lumped_[c].update(gas, coupling.chamber, loads_->faceChamber, loads_->faceShare);
    state.crackVolume = lumped_[c].volume();
    state.crackLength = gas.length;
    state.cracks = gas.cracks;
    if (state.ventConduit < 0) {
      continue;
    }
    const bool wasOpen = state.vent.area > 0.0;
    const auto &vent = gas.vent;
    if (vent.area <= 0.0) {
      if (wasOpen) {
        network_->setConduitOpen(state.ventConduit, false);
      }
      state.vent = vent;
      continue;
    }
    const double tolerance = settings_.ventUpdateTolerance;
    const bool changed = !wasOpen || std::abs(vent.area - state.vent.area) > tolerance * state.vent.area ||
                         std::abs(vent.length - state.vent.length) > tolerance * state.vent.length;
    if (changed) {
      const double diameter = gas::slitHydraulicDiameter(vent.aperture);
      const double length = std::max(vent.length, vent.aperture);
      network_->setConduitGeometry(state.ventConduit,
                                   {vent.area, vent.area, length, diameter, coupling.crackFriction});
      network_->setConduitOpen(state.ventConduit, true);
      state.vent = vent;
    }
  }
  // The driven chambers: the coupled ones, then each coupling's crack chambers in their order
  // (the order every loop over crackChambers_ meets them in); those added by this update join at
  // their current volume.
  const auto before = drivenIndex();
  const std::size_t n = couplings_.size();
  std::vector<int> driven(driven_.begin(), driven_.begin() + static_cast<std::ptrdiff_t>(n));
  std::vector<double> volumes(volumes_.begin(), volumes_.begin() + static_cast<std::ptrdiff_t>(n));
  std::vector<double> held;
  if (!heldVolumes_.empty()) {
    held.assign(heldVolumes_.begin(), heldVolumes_.begin() + static_cast<std::ptrdiff_t>(n));
  }
  for (const auto &chambers : crackChambers_) {
    if (!chambers) {
      continue;
    }
    for (const auto &crack : chambers->chambers()) {
      const int known = static_cast<std::size_t>(crack.chamber) < before.size()
                            ? before[static_cast<std::size_t>(crack.chamber)]
                            : -1;
      driven.push_back(crack.chamber);
      volumes.push_back(known >= 0 ? volumes_[static_cast<std::size_t>(known)] : crack.volume);
      if (!heldVolumes_.empty()) {
        held.push_back(known >= 0 ? heldVolumes_[static_cast<std::size_t>(known)] : crack.volume);
      }
    }
  }
  driven_ = std::move(driven);
  volumes_ = std::move(volumes);
  heldVolumes_ = std::move(held);
}

void CoupledSimulation::joinCracks(double t) {
  const auto start = Clock::now();
  for (auto &lumped : lumped_) {
    lumped.resetJoined();
  }
  updateCracks(t);
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    volumes_[c] += lumped_[c].joined();
  }
  takeCrackVolumes(volumes_); // with what they joined; chambers added now start at theirs
  for (std::size_t d = 0; d < driven_.size(); ++d) {
    network_->setExternalVolume(driven_[d], t, volumes_[d], 0.0);
  }
  integrator_->restart(); // new crack chambers join the state; the step loads the solid after
  crackSeconds_ += seconds(start);
}

void CoupledSimulation::takeCrackVolumes(std::vector<double> &volumes) const {
  std::size_t i = couplings_.size();
  for (const auto &chambers : crackChambers_) {
    if (!chambers) {
      continue;
    }
    for (const auto &crack : chambers->chambers()) {
      if (i >= driven_.size() || driven_[i] != crack.chamber) {
        // A volume given to the wrong chamber moves gas without work (the borehole's parts once
        // swapped their cracks' volumes this way): stop rather than go on.
        throw Error("coupling: the crack chambers are out of step with the driven chambers");
      }
      volumes[i++] = crack.volume;
    }
  }
}

void CoupledSimulation::measureEnclosures() {
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    const Enclosure e = enclosures_[c].measure(*solid_);
    states_[c].holeVolume = e.volume;
    states_[c].holeRate = e.rate;
  }
}

CoupledSimulation::WallWork CoupledSimulation::wallWork() const {
  WallWork work;
  work.chamber.assign(couplings_.size(), {});
  std::unordered_map<std::string, std::vector<solid::PressureWork>> boundaries; // read once each
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    auto found = boundaries.find(couplings_[c].boundary);
    if (found == boundaries.end()) {
      found = boundaries.emplace(couplings_[c].boundary, solid_->pressureWork(couplings_[c].boundary)).first;
    }
    const auto add = [&total = work.chamber[c]](const solid::PressureWork &face) {
      total.work += face.work;
      total.sweptVolume += face.sweptVolume;
      total.sweptRate += face.sweptRate;
    };
    for (int k : ownedFaces_[c]) {
      add(found->second[static_cast<std::size_t>(k)]);
    }
    if (!couplings_[c].piston.empty()) {
      for (const auto &face : solid_->pressureWork(couplings_[c].piston)) {
        add(face);
      }
    }
  }
  work.crackFace = solid_->crackPressureWork();
  return work;
}

std::vector<int> CoupledSimulation::drivenIndex() const {
  std::vector<int> index(static_cast<std::size_t>(network_->chamberCount()), -1);
  for (std::size_t i = 0; i < driven_.size(); ++i) {
    index[static_cast<std::size_t>(driven_[i])] = static_cast<int>(i);
  }
  return index;
}

std::vector<double> CoupledSimulation::sweptRates() const {
  // Nothing has moved the solid since the last advance ended: its accounts then are the ones now.
  const WallWork &now = wallWork_;
  std::vector<double> rate(driven_.size(), 0.0);
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    rate[c] = now.chamber[c].sweptRate;
  }
  const auto drivenOf = drivenIndex();
  for (std::size_t i = 0; i < now.crackFace.size() && i < loads_->faceChamber.size(); ++i) {
    const int chamber = loads_->faceChamber[i];
    if (chamber >= 0 && drivenOf[static_cast<std::size_t>(chamber)] >= 0) {
      rate[static_cast<std::size_t>(drivenOf[static_cast<std::size_t>(chamber)])] +=
          loads_->faceShare[i] * now.crackFace[i].sweptRate;
    }
  }
  return rate;
}

CoupledSimulation::Sweep CoupledSimulation::sweep(const WallWork &before, const WallWork &after) const {
  Sweep out;
  out.driven.assign(driven_.size(), 0.0);
  const auto drivenOf = drivenIndex();
  for (std::size_t c = 0; c < couplings_.size(); ++c) {
    out.work += after.chamber[c].work - before.chamber[c].work;
    out.driven[c] += after.chamber[c].sweptVolume - before.chamber[c].sweptVolume;
  }
  out.crackFace.assign(after.crackFace.size(), 0.0);
  for (std::size_t i = 0; i < after.crackFace.size(); ++i) {
    const auto last = i < before.crackFace.size() ? before.crackFace[i] : solid::PressureWork{};
    out.work += after.crackFace[i].work - last.work;
    const int chamber = i < loads_->faceChamber.size() ? loads_->faceChamber[i] : -1;
    if (chamber >= 0) {
      out.crackFace[i] = loads_->faceShare[i] * (after.crackFace[i].sweptVolume - last.sweptVolume);
    }
    if (chamber >= 0 && drivenOf[static_cast<std::size_t>(chamber)] >= 0) {
      out.driven[static_cast<std::size_t>(drivenOf[static_cast<std::size_t>(chamber)])] += out.crackFace[i];
    }
  }
  return out;
}

void CoupledSimulation::advanceGas(double from, double to, std::span<const double> volumeFrom,
                                   std::span<const double> volumeTo) {
  const auto start = Clock::now();
  const double span = to - from;
  for (std::size_t i = 0; i < driven_.size(); ++i) {
    network_->setExternalVolume(driven_[i], from, volumeFrom[i],
                                span > 0.0 ? (volumeTo[i] - volumeFrom[i]) / span : 0.0);
  }
  integrator_->restart();
  integrator_->advanceTo(to);
  gasSeconds_ += seconds(start);
}

double CoupledSimulation::gasWork() const {
  return network_->balance(integrator_->time(), integrator_->state()).work;
}

double CoupledSimulation::macroStep(double limit) {
  const auto stepStart = Clock::now();
  const double gasBefore = gasSeconds_;
  const double solidBefore = solidSeconds_;
  const double t0 = time_;
  // k whole solid steps, unless the limit or the next detonation cell is within reach: then land on
  // it. A cell's gas then enters at a step's start, and the load (the half step's pressure) is that
  // of the gas doing the step's work, not of the gas before the cell (a cell within a step made
  // the interface work differ by ~1e-3 of the energy released while the column detonates).
  const auto &cells = network_->detonations();
  const auto nextCell =
      std::upper_bound(cells.begin(), cells.end(), t0 * (1.0 + 1e-12),
                       [](double t, const gas::DetonationEvent &cell) { return t < cell.time; });
  if (nextCell != cells.end()) {
    limit = std::min(limit, nextCell->time);
  }
  const double dt = solid_->timeStep();
  const int k = stepsPerMacroStep_;
  const std::vector<double> pressuresBefore = pressures_;
  const bool landing = t0 + (k + 0.5) * dt >= limit;
  double t1 = t0;
  for (int i = 0; i < k && !landing; ++i) {
    t1 += dt; // as the solid adds its steps, so that k steps end on it exactly
  }
  t1 = landing ? limit : t1;
  double span = t1 - t0;
  if (!(span > 0.0)) {
    throw SolverError("coupling: no positive macro step at t = " + numberText(t0) + " s");
  }
  const bool heldBefore = holding(t0);
  if (settings_.loading == Loading::held && !heldBefore && !heldVolumes_.empty()) {
    // The held pressure ends: the gas expands at once into the volume the wall has reached.
    heldVolumes_.clear();
  }
  // The cracks the gas reaches, when due, from the solid as it is: faces joined change the volumes
  // at once (a free expansion into space already open, no work), before anything loads the solid,
  // so that its load is the pressure of the gas that fills them. While the pressure is held, the
  // gas stays out of the cracks (ref. [15]'s algorithm).
  if (macroSteps_ > 0 && macroSteps_ % settings_.crackUpdateInterval == 0 && !heldBefore) {
    joinCracks(t0);
  }
  const double workBefore = gasWork();
  std::vector<double> start = heldBefore ? heldVolumes_ : volumes_;

  const auto advanceSolid = [&] {
    const auto solidStart = Clock::now();
    if (landing) {
      solid_->advanceTo(t1);
    } else if (k > 1) {
      // k stable steps to the planned end, where the gas's half step already points; a stable
      // step that a crack changes on the way must not carry the solid past it (or past a cell, a
      // record, the end): the last steps land on it.
      while (solid_->time() + 1.5 * solid_->timeStep() < t1) {
        (void)solid_->step();
      }
      solid_->advanceTo(t1);
    } else {
      // One stable step, exactly, so that the coupling never changes the solid's steps.
      (void)solid_->step();
      t1 = solid_->time();
      span = t1 - t0;
    }
    solidSeconds_ += seconds(solidStart);
  };
  // The solid advances under fixed pressures; each driven chamber's volume then moves by what its
  // walls swept under them, so that the gas gives exactly the work its walls took.
  Sweep swept;
  const auto advanceWall = [&] {
    // Nothing adds to the faces' accounts between two advances: the last one's end is this start.
    advanceSolid();
    WallWork workAfterSolid = wallWork();
    swept = sweep(wallWork_, workAfterSolid);
    wallWork_ = std::move(workAfterSolid);
    std::vector<double> end = volumes_;
    for (std::size_t c = 0; c < couplings_.size(); ++c) {
      end[c] += swept.driven[c];
      if (crackChambers_[c]) {
        crackChambers_[c]->moveWalls(swept.crackFace);
      }
      lumped_[c].moveWalls(swept.crackFace);
      if (!(end[c] > 0.0) && !holding(t1)) {
        throw SolverError("coupling: the gas volume of chamber '" +
                          network_->chamber(couplings_[c].chamber).name + "' is " + numberText(end[c]) +
                          " m^3 at t = " + numberText(t1) + " s (the solid has closed it)");
      }
    }
    takeCrackVolumes(end);
    measureEnclosures();
    return end;
  };
  std::vector<double> end;
  if (settings_.splitting == Splitting::lie) {
    loadSolid();
    end = advanceWall();
    advanceGas(t0, t1, start, heldBefore ? start : end);
  } else {
    const auto rate = sweptRates();
    std::vector<double> half(driven_.size(), 0.0);
    for (std::size_t d = 0; d < driven_.size(); ++d) {
      half[d] = heldBefore ? start[d] : std::max(start[d] + 0.5 * span * rate[d], 0.5 * start[d]);
    }
    advanceGas(t0, t0 + 0.5 * span, start, half);
    time_ = t0 + 0.5 * span;
    loadSolid();
    end = advanceWall();
    advanceGas(t0 + 0.5 * span, t1, half,
               heldBefore ? std::span<const double>(half) : std::span<const double>(end));
  }
  time_ = t1;
  ++macroSteps_;
  releasePistons();

  // Work across the interface over this step: what the gas gave (its P dV) against what the solid
  // took from its pressure loads.
  const double gasWorkStep = gasWork() - workBefore;
  if (heldBefore) {
    balance_.heldWork += swept.work;
  } else {
    balance_.loadWork += swept.work;
    balance_.largestStepMismatch = std::max(balance_.largestStepMismatch, std::abs(gasWorkStep - swept.work));
  }
  balance_.gasWork += gasWorkStep;
  volumes_ = std::move(end);
  if (!holding(t1)) {
    for (std::size_t i = 0; i < driven_.size(); ++i) {
      network_->setExternalVolume(driven_[i], t1, volumes_[i], 0.0);
    }
  }
  // The pressures now, for records; the next step loads the solid (Lie with these, Strang with its
  // half step's), so that the loads stay what the solid carried over this one.
  readGas();
  adaptMacroStep(pressuresBefore, span / (k * dt));
  couplingSeconds_ += seconds(stepStart) - (gasSeconds_ - gasBefore) - (solidSeconds_ - solidBefore);
  return span;
}

void CoupledSimulation::adaptMacroStep(std::span<const double> pressuresBefore, double share) {
  if (settings_.maxSolidStepsPerMacroStep <= settings_.solidStepsPerMacroStep) {
    return;
  }
  // The change that matters is the load's: measured against the largest pressure, so that a crack
  // chamber filling from the atmosphere counts by what it adds, not by its own ratio.
  double largest = 0.0;
  double change = 0.0;
  for (const int chamber : driven_) {
    const auto i = static_cast<std::size_t>(chamber);
    const double before = i < pressuresBefore.size() ? pressuresBefore[i] : 0.0;
    largest = std::max({largest, before, pressures_[i]});
    change = std::max(change, std::abs(pressures_[i] - before));
  }
  const double target = settings_.macroStepPressureChange;
  // Per planned step: a step cut short to land on a cell or a record changes the pressures less.
  const double ratio = largest > 0.0 ? change / largest / std::max(share, 1e-3) : 0.0;
  // Halved at once when the pressures move too fast (a cell, a new crack, a gas spring ringing),
  // grown by one step at a time while they move at less than half the target.
  if (ratio > target) {
    stepsPerMacroStep_ = std::max(settings_.solidStepsPerMacroStep, stepsPerMacroStep_ / 2);
  } else if (ratio < 0.5 * target) {
    stepsPerMacroStep_ = std::min(settings_.maxSolidStepsPerMacroStep, stepsPerMacroStep_ + 1);
  }
}

void CoupledSimulation::advanceTo(double time) {
  while (time_ < time * (1.0 - 1e-14)) {
    (void)macroStep(time);
  }
}

} // namespace blast::coupling
