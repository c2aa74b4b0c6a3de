#include "blast/gas/ChamberNetwork.h"

#include "ConduitDuct.h"
#include "blast/core/Error.h"
#include "blast/core/NumberText.h"
#include "blast/gas/ViscousConduit.h"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace blast::gas {
namespace {

// Density at pressure P and temperature T: P(rho, T) increases with rho for every EOS we
// register, so a bracketed root is safe.
double densityFromPressure(const EquationOfState &eos, double pressure, double temperature) {
  const double idealGuess = pressure / (eos.gasConstant() * temperature);
  const double upper = std::min(eos.maxDensity() * (1.0 - 1e-12), 1e6);
  auto residual = [&](double rho) { return eos.pressure(rho, temperature) - pressure; };
  double lo = std::min(idealGuess, upper) * 1e-3;
  double hi = std::min(idealGuess, upper);
  if (residual(hi) < 0.0) {
    lo = hi;
    hi = upper;
    if (residual(hi) < 0.0) {
      throw InputError("pressure " + numberText(pressure) + " Pa at " + numberText(temperature) +
                       " K is beyond the range of the '" + eos.name() + "' equation of state");
    }
  }
  boost::math::tools::eps_tolerance<double> tolerance(50);
  std::uintmax_t iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve(residual, lo, hi, tolerance, iterations);
  return 0.5 * (a + b);
}

double interpolate(const std::vector<double> &x, const std::vector<double> &y, double t, double &slope) {
  if (t <= x.front()) {
    slope = 0.0;
    return y.front();
  }
  if (t >= x.back()) {
    slope = 0.0;
    return y.back();
  }
  const auto upper = std::upper_bound(x.begin(), x.end(), t);
  const auto i = static_cast<std::size_t>(upper - x.begin());
  slope = (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + slope * (t - x[i - 1]);
}

constexpr std::size_t kAccumulators = 3; // vented mass, vented energy, work

} // namespace

ChamberNetwork::ChamberNetwork(std::shared_ptr<const EquationOfState> eos, FlowMode mode)
    : eos_(std::move(eos)), mode_(mode), tables_(eos_, mode_) {
  realGas_ = !eos_->isPerfectGas();
}

void ChamberNetwork::structureChanged() {
  patternBuilt_ = false;
  ++structureVersion_;
}

int ChamberNetwork::addChamber(const ChamberSpec &spec, VolumeLaw law) {
  if (findChamber(spec.name) >= 0) {
    throw InputError("chamber name '" + spec.name + "' is used twice");
  }
  ChamberEntry entry;
  entry.spec = spec;
  entry.law = spec.reservoir ? VolumeLaw::constant : law;
  entry.externalVolume = spec.volume;
  if (law == VolumeLaw::table &&
      (spec.volumeTableTime.size() < 2 || spec.volumeTableTime.size() != spec.volumeTableValue.size() ||
       !std::is_sorted(spec.volumeTableTime.begin(), spec.volumeTableTime.end()))) {
    throw InputError("chamber '" + spec.name +
                     "': a volume table needs >= 2 increasing times, one volume each");
  }
  // Solved once here: the balance asks for the initial state at every record.
  entry.initialDensity = densityFromPressure(*eos_, spec.pressure, spec.temperature);
  entry.initialEnergy = eos_->internalEnergy(entry.initialDensity, spec.temperature);
  if (spec.reservoir) {
    entry.fixed.density = entry.initialDensity;
    entry.fixed.specificEnergy = entry.initialEnergy;
  } else {
    // Appended: the slots of everything added before stay where they are.
    entry.slot = dynamicSlots_;
    dynamicSlots_ += 2;
  }
  chambers_.push_back(std::move(entry));
  chamberNames_.emplace(spec.name, chamberCount() - 1);
  structureChanged();
  return chamberCount() - 1;
}

int ChamberNetwork::findChamber(const std::string &name) const {
  const auto found = chamberNames_.find(name);
  return found == chamberNames_.end() ? -1 : found->second;
}

int ChamberNetwork::addConduit(const ConduitSpec &spec) {
  if (spec.from < 0 || spec.from >= chamberCount() || spec.to < 0 || spec.to >= chamberCount() ||
      spec.from == spec.to) {
    throw InputError("conduit '" + spec.name + "' must join two different existing chambers");
  }
  if (chambers_[spec.from].slot < 0 && chambers_[spec.to].slot < 0) {
    throw InputError("conduit '" + spec.name + "' joins two reservoirs");
  }
  if (!(spec.linearFlowDeficit > 0.0 && spec.linearFlowDeficit <= 0.01)) {
    throw InputError("conduit '" + spec.name + "': the linear-flow band must be in (0, 0.01]");
  }
  ConduitEntry entry;
  entry.spec = spec;
  entry.open = spec.opensOn.empty();
  buildCharacteristics(entry);
  conduits_.push_back(std::move(entry));
  structureChanged();
  return conduitCount() - 1;
}

int ChamberNetwork::addBody(const BodySpec &body) {
  if (body.chamber < 0 || body.chamber >= chamberCount() || chambers_[body.chamber].slot < 0) {
    throw InputError("body '" + body.name + "' must sit in a non-reservoir chamber");
  }
  if (chambers_[body.chamber].body >= 0) {
    throw InputError("chamber '" + chambers_[body.chamber].spec.name + "' already has a moving body");
  }
  BodyEntry entry;
  entry.spec = body;
  entry.slot = dynamicSlots_;
  dynamicSlots_ += 2;
  bodies_.push_back(entry);
  chambers_[body.chamber].law = VolumeLaw::body;
  chambers_[body.chamber].body = bodyCount() - 1;
  structureChanged();
  return bodyCount() - 1;
}

void ChamberNetwork::addCharge(const ChargeSpec &charge) {
  if (charge.chamber < 0 || charge.chamber >= chamberCount() || chambers_[charge.chamber].slot < 0) {
    throw InputError("a charge must sit in a non-reservoir chamber");
  }
  const int stated = (charge.specificEnergy > 0.0 ? 1 : 0) + (charge.temperature > 0.0 ? 1 : 0) +
                     (charge.pressure > 0.0 ? 1 : 0);
  if (stated != 1) {
    throw InputError("a charge states its explosion state by exactly one of specific energy (J/kg), "
                     "temperature (K) and pressure (Pa)");
  }
  if (charge.pressure > 0.0 && !(charge.density > 0.0)) {
    throw InputError("a charge that states its explosion pressure needs its density (kg/m^3, > 0)");
  }
  ChamberEntry &entry = chambers_[charge.chamber];
  const double volume = charge.density > 0.0 ? charge.mass / charge.density : 0.0;
  // An external chamber's volume is only known once its solid is (setInitialVolume checks it then).
  if (volume > 0.0 && entry.law != VolumeLaw::external) {
    // At t = 0 a body has not moved: its chamber has its initial volume.
    const std::vector<double> y0(stateSize(), 0.0);
    double enclosure = 0.0;
    double rate = 0.0;
    volumeOf(entry, 0.0, y0, enclosure, rate);
    const double free = enclosure - entry.initialChargeVolume;
    if (!(volume < free)) {
      throw InputError("the charge's explosive (mass / density = " + numberText(volume) +
                       " m^3) does not fit in chamber '" + entry.spec.name + "' (" + numberText(free) +
                       " m^3 free): the density must be > " + numberText(charge.mass / free) + " kg/m^3");
    }
  }
  const auto events = detonationSchedule(charge, *eos_);
  entry.initialChargeVolume += volume;
  entry.chargeVolume += volume;
  detonations_.insert(detonations_.end(), events.begin(), events.end());
  std::stable_sort(detonations_.begin(), detonations_.end(),
                   [](const DetonationEvent &a, const DetonationEvent &b) { return a.time < b.time; });
  structureChanged();
}

double ChamberNetwork::initialEnclosure(int i) const {
  const ChamberEntry &entry = chambers_.at(i);
  if (entry.law == VolumeLaw::external || entry.slot < 0) {
    return 0.0;
  }
  const std::vector<double> y0(stateSize(), 0.0); // at t = 0 a body has not moved
  double enclosure = 0.0;
  double rate = 0.0;
  volumeOf(entry, 0.0, y0, enclosure, rate);
  return enclosure;
}

void ChamberNetwork::setExternalVolume(int chamber, double time, double volume, double volumeRate) {
  auto &entry = chambers_.at(chamber);
  if (entry.law != VolumeLaw::external) {
    throw Error("chamber '" + entry.spec.name + "' does not take its volume from outside");
  }
  if (!(volume > 0.0) || !std::isfinite(volumeRate) || !std::isfinite(time)) {
    throw Error("chamber '" + entry.spec.name + "': external volume " + numberText(volume) + " m^3 (rate " +
                numberText(volumeRate) + " m^3/s) must be positive and finite");
  }
  entry.externalVolume = volume;
  entry.externalRate = volumeRate;
  entry.externalTime = time;
}

void ChamberNetwork::setInitialVolume(int chamber, double volume) {
  auto &entry = chambers_.at(chamber);
  if (entry.law != VolumeLaw::external || !(volume > 0.0) || !std::isfinite(volume)) {
    throw Error("chamber '" + entry.spec.name + "': an initial volume of " + numberText(volume) +
                " m^3 needs an external chamber and a positive volume");
  }
  if (!(volume > entry.initialChargeVolume)) {
    throw Error("chamber '" + entry.spec.name + "': its charges' explosive (" +
                numberText(entry.initialChargeVolume) + " m^3) does not fit in its volume of " +
                numberText(volume) + " m^3");
  }
  entry.spec.volume = volume;
}

void ChamberNetwork::setConduitGeometry(int conduit, const ConduitGeometry &geometry) {
  auto &entry = conduits_.at(conduit);
  entry.spec.geometry = geometry;
  buildCharacteristics(entry);
}

void ChamberNetwork::shareCrackCharacteristics(double logStep) {
  tables_.shareCrackCharacteristics(logStep); // conduits added or updated from now on take its tables
}

void ChamberNetwork::setConduitOpen(int conduit, bool open) {
  conduits_.at(conduit).open = open;
}

bool ChamberNetwork::conduitOpen(int conduit) const {
  return conduits_.at(conduit).open;
}

std::size_t ChamberNetwork::stateSize() const {
  return static_cast<std::size_t>(dynamicSlots_) + kAccumulators;
}

int ChamberNetwork::ventedMassSlot() const {
  return dynamicSlots_;
}

std::vector<double> ChamberNetwork::initialState() const {
  std::vector<double> y(stateSize(), 0.0);
  for (const auto &entry : chambers_) {
    if (entry.slot < 0) {
      continue;
    }
    // The air (or initial gas) fills what the explosive leaves.
    const double mass = entry.initialDensity * (entryVolume(entry, 0.0, y) - entry.initialChargeVolume);
    y[entry.slot] = mass;
    y[entry.slot + 1] = mass * entry.initialEnergy;
  }
  return y;
}

double ChamberNetwork::entryVolume(const ChamberEntry &entry, double t, std::span<const double> y) const {
  // An external chamber's gas fills its spec volume: later setExternalVolume calls move the
  // volume, not the gas it started with.
  if (entry.law == VolumeLaw::external) {
    return entry.spec.volume;
  }
  double volume = 0.0;
  double rate = 0.0;
  volumeOf(entry, t, y, volume, rate);
  return volume;
}

std::vector<double> ChamberNetwork::carryState(double t, std::span<const double> y) {
  if (y.size() < kAccumulators || y.size() > stateSize()) {
    throw Error("carryState: a state of " + std::to_string(y.size()) +
                " entries is not an earlier layout of " + "this network (" + std::to_string(stateSize()) +
                " entries)");
  }
  const std::size_t carried = y.size() - kAccumulators;
  std::vector<double> grown(stateSize(), 0.0);
  std::copy_n(y.begin(), carried, grown.begin());
  std::copy_n(y.begin() + static_cast<std::ptrdiff_t>(carried), kAccumulators,
              grown.begin() + ventedMassSlot());
  for (auto &entry : chambers_) {
    if (entry.slot < 0 || static_cast<std::size_t>(entry.slot) < carried) {
      continue;
    }
    const double mass = entry.initialDensity * entryVolume(entry, t, grown);
    const double energy = mass * entry.initialEnergy;
    grown[static_cast<std::size_t>(entry.slot)] = mass;
    grown[static_cast<std::size_t>(entry.slot) + 1] = energy;
    entry.addedDuringRun = true;
    addedMass_ += mass;
    addedEnergy_ += energy;
  }
  return grown;
}

std::vector<double> ChamberNetwork::stateScales() const {
  std::vector<double> scale(stateSize(), 1.0);
  const auto y0 = initialState();
  double totalMass = 0.0;
  double totalEnergy = 0.0;
  std::vector<double> chargeMass(chambers_.size(), 0.0);
  for (const auto &event : detonations_) {
    chargeMass[event.chamber] += event.mass;
  }
  for (std::size_t i = 0; i < chambers_.size(); ++i) {
    const auto &entry = chambers_[i];
    if (entry.slot < 0) {
      continue;
    }
    const double mass = std::max(y0[entry.slot], chargeMass[i]);
    const double specific = std::max(y0[entry.slot + 1] / std::max(y0[entry.slot], 1e-300), 1e5);
    scale[entry.slot] = std::max(mass, 1e-12);
    scale[entry.slot + 1] = std::max(mass * specific, 1e-6);
    totalMass += scale[entry.slot];
    totalEnergy += scale[entry.slot + 1];
  }
  // A chamber that starts (nearly) empty and is filled or emptied by its conduits (a crack
  // chamber, a vented vessel near the end) is measured against a share of the network's gas, not
  // its own few micrograms: otherwise its absolute tolerance, ~1e-14 kg, resolves its fast
  // quasi-steady exchange in steps of nanoseconds. 1e-4 of the network's gas keeps the absolute
  // error of such a chamber at 1e-4 x absolute_tolerance of all the gas.
  const double massFloor = 1e-4 * totalMass;
  const double energyFloor = 1e-4 * totalEnergy;
  for (const auto &entry : chambers_) {
    if (entry.slot >= 0) {
      scale[entry.slot] = std::max(scale[entry.slot], massFloor);
      scale[entry.slot + 1] = std::max(scale[entry.slot + 1], energyFloor);
    }
  }
  for (const auto &body : bodies_) {
    scale[body.slot] = std::max(body.spec.travel, 1e-6);
    scale[body.slot + 1] = std::max(std::sqrt(2.0 * totalEnergy / body.spec.mass), 1e-3);
  }
  const int vented = ventedMassSlot();
  scale[vented] = std::max(totalMass, 1e-12);
  scale[vented + 1] = std::max(totalEnergy, 1e-6);
  scale[vented + 2] = std::max(totalEnergy, 1e-6);
  return scale;
}

void ChamberNetwork::volumeOf(const ChamberEntry &entry, double t, std::span<const double> y, double &volume,
                              double &rate) const {
  switch (entry.law) {
  case VolumeLaw::constant:
    volume = entry.spec.volume;
    rate = 0.0;
    return;
  case VolumeLaw::table:
    volume = interpolate(entry.spec.volumeTableTime, entry.spec.volumeTableValue, t, rate);
    return;
  case VolumeLaw::external:
    volume = entry.externalVolume + entry.externalRate * (t - entry.externalTime);
    rate = entry.externalRate;
    return;
  case VolumeLaw::body: {
    const BodyEntry &body = bodies_[entry.body];
    const double travel = std::clamp(y[body.slot], 0.0, body.spec.travel);
    volume = entry.spec.volume + body.spec.boreArea * travel;
    rate = body.exited ? 0.0 : body.spec.boreArea * y[body.slot + 1];
    return;
  }
  }
}

void ChamberNetwork::updateChamberStates(double t, std::span<const double> y) const {
  if (y.size() != stateSize()) {
    throw Error("a state of " + std::to_string(y.size()) + " entries for a network of " +
                std::to_string(stateSize()) + ": after the network changed, restart its integrator");
  }
  ChamberArrays &a = thermo_;
  const std::size_t n = chambers_.size();
  for (auto *column : {&a.mass, &a.energy, &a.volume, &a.volumeRate, &a.density, &a.specificEnergy,
                       &a.temperature, &a.pressure, &a.soundSpeed, &a.enthalpy}) {
    column->resize(n);
  }
  bool physical = true;
  for (std::size_t i = 0; i < n; ++i) {
    const auto &entry = chambers_[i];
    if (entry.slot < 0) {
      a.mass[i] = 0.0;
      a.energy[i] = 0.0;
      a.volume[i] = 0.0;
      a.volumeRate[i] = 0.0;
      a.density[i] = entry.fixed.density;
      a.specificEnergy[i] = entry.fixed.specificEnergy;
      continue;
    }
    volumeOf(entry, t, y, a.volume[i], a.volumeRate[i]);
    a.volume[i] -= entry.chargeVolume;
    a.mass[i] = y[static_cast<std::size_t>(entry.slot)];
    a.energy[i] = y[static_cast<std::size_t>(entry.slot) + 1];
    physical &= a.mass[i] > 0.0 && a.energy[i] > 0.0 && a.volume[i] > 0.0;
    a.density[i] = a.mass[i] / a.volume[i];
    a.specificEnergy[i] = a.energy[i] / a.mass[i];
  }
  if (!physical) {
    reportNonPhysical();
  }
  eos_->thermalStates(a.density, a.specificEnergy, a.temperature, a.pressure);
  const double gammaR = eos_->gamma() * eos_->gasConstant();
  for (std::size_t i = 0; i < n; ++i) {
    a.soundSpeed[i] = std::sqrt(gammaR * a.temperature[i]);
    a.enthalpy[i] = a.specificEnergy[i] + a.pressure[i] / a.density[i];
  }
  if (realGas_) {
    a.nonIdeality.resize(n);
    const double r = eos_->gasConstant();
    for (std::size_t i = 0; i < n; ++i) {
      a.nonIdeality[i] = RealGasCharacteristic::nonIdeality(a.density[i], a.temperature[i], a.pressure[i], r);
    }
  }
}

void ChamberNetwork::reportNonPhysical() const {
  for (std::size_t i = 0; i < chambers_.size(); ++i) {
    if (chambers_[i].slot >= 0 &&
        !(thermo_.mass[i] > 0.0 && thermo_.energy[i] > 0.0 && thermo_.volume[i] > 0.0)) {
      throw SolverError("chamber '" + chambers_[i].spec.name + "' reached a non-physical state (mass " +
                        numberText(thermo_.mass[i]) + " kg, energy " + numberText(thermo_.energy[i]) +
                        " J, volume " + numberText(thermo_.volume[i]) + " m^3)");
    }
  }
  throw SolverError("a chamber reached a non-physical state");
}

ChamberState ChamberNetwork::stateAt(int i) const {
  const auto k = static_cast<std::size_t>(i);
  ChamberState s;
  s.mass = thermo_.mass[k];
  s.energy = thermo_.energy[k];
  s.volume = thermo_.volume[k];
  s.volumeRate = thermo_.volumeRate[k];
  s.density = thermo_.density[k];
  s.specificEnergy = thermo_.specificEnergy[k];
  s.temperature = thermo_.temperature[k];
  s.pressure = thermo_.pressure[k];
  s.soundSpeed = thermo_.soundSpeed[k];
  s.enthalpy = thermo_.enthalpy[k];
  return s;
}

ChamberState ChamberNetwork::chamberState(int i, double t, std::span<const double> y) const {
  if (i < 0 || i >= chamberCount()) {
    throw Error("no chamber " + std::to_string(i));
  }
  updateChamberStates(t, y);
  return stateAt(i);
}

ConduitFlow ChamberNetwork::conduitFlow(int k, double t, std::span<const double> y) const {
  if (k < 0 || k >= conduitCount()) {
    throw Error("no conduit " + std::to_string(k));
  }
  updateChamberStates(t, y);
  return evaluateConduit(k, false).flow;
}

std::vector<ChamberState> ChamberNetwork::chamberStates(double t, std::span<const double> y) const {
  updateChamberStates(t, y);
  std::vector<ChamberState> states(chambers_.size());
  for (int i = 0; i < chamberCount(); ++i) {
    states[static_cast<std::size_t>(i)] = stateAt(i);
  }
  return states;
}

void ChamberNetwork::observe(double t, std::span<const double> y, std::vector<ChamberState> &chambers,
                             std::vector<ConduitFlow> &conduits) const {
  updateChamberStates(t, y);
  chambers.resize(chambers_.size());
  for (int i = 0; i < chamberCount(); ++i) {
    chambers[static_cast<std::size_t>(i)] = stateAt(i);
  }
  conduits.resize(conduits_.size());
  for (int k = 0; k < conduitCount(); ++k) {
    conduits[static_cast<std::size_t>(k)] = evaluateConduit(k, false).flow;
  }
}

double ChamberNetwork::bodyKineticEnergy(int b, std::span<const double> y) const {
  const auto &body = bodies_.at(b);
  const double velocity = y[body.slot + 1];
  return 0.5 * body.spec.mass * velocity * velocity;
}

// A trial state the integrator will retry with a smaller step: which conduit, between which states.
std::string ChamberNetwork::nonFiniteFlow(int k, const char *what) const {
  const auto &spec = conduits_[static_cast<std::size_t>(k)].spec;
  const auto state = [&](int i) {
    const auto u = static_cast<std::size_t>(i);
    return "'" + chambers_[u].spec.name + "' (" + numberText(thermo_.pressure[u]) + " Pa, " +
           numberText(thermo_.density[u]) + " kg/m^3)";
  };
  return "conduit '" + spec.name + "': non-finite " + what + " between " + state(spec.from) + " and " +
         state(spec.to);
}

void ChamberNetwork::implicitRhs(double t, std::span<const double> y, std::span<double> ydot) const {
  std::fill(ydot.begin(), ydot.end(), 0.0);
  updateChamberStates(t, y);
  const int vented = ventedMassSlot();
  for (int k = 0; k < conduitCount(); ++k) {
    double massFlow = 0.0;
    double energyFlow = 0.0;
    conduitMassFlow(k, massFlow, energyFlow);
    if (!std::isfinite(massFlow) || !std::isfinite(energyFlow)) {
      throw SolverError(nonFiniteFlow(k, "flow"));
    }
    // A reservoir end books the flow on the vented accumulators instead.
    const int from = chambers_[conduits_[k].spec.from].slot;
    const int to = chambers_[conduits_[k].spec.to].slot;
    const auto fromSlot = static_cast<std::size_t>(from >= 0 ? from : vented);
    const auto toSlot = static_cast<std::size_t>(to >= 0 ? to : vented);
    ydot[fromSlot] -= massFlow;
    ydot[fromSlot + 1] -= energyFlow;
    ydot[toSlot] += massFlow;
    ydot[toSlot + 1] += energyFlow;
  }
}

void ChamberNetwork::explicitRhs(double t, std::span<const double> y, std::span<double> ydot) const {
  std::fill(ydot.begin(), ydot.end(), 0.0);
  updateChamberStates(t, y);
  const int work = ventedMassSlot() + 2;
  for (std::size_t i = 0; i < chambers_.size(); ++i) {
    const auto &entry = chambers_[i];
    if (entry.slot < 0) {
      continue;
    }
    const double power = thermo_.pressure[i] * thermo_.volumeRate[i];
    if (!std::isfinite(power)) {
      throw SolverError("chamber '" + entry.spec.name + "': non-finite expansion work (pressure " +
                        numberText(thermo_.pressure[i]) + " Pa, volume rate " +
                        numberText(thermo_.volumeRate[i]) + " m^3/s)");
    }
    ydot[entry.slot + 1] -= power;
    ydot[work] += power;
  }
  for (const auto &body : bodies_) {
    const double velocity = y[body.slot + 1];
    ydot[body.slot] = velocity;
    ydot[body.slot + 1] =
        body.exited ? 0.0
                    : bodyAcceleration(
                          body.spec, thermo_.pressure[static_cast<std::size_t>(body.spec.chamber)], velocity);
  }
}

void ChamberNetwork::buildPattern() const {
  const std::size_t n = stateSize();
  // (column, row), sorted and made unique below: rebuilt at every change of a growing network.
  std::vector<std::pair<std::int64_t, std::int64_t>> entries;
  entries.reserve(n + 24 * conduits_.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto diagonal = static_cast<std::int64_t>(i);
    entries.emplace_back(diagonal, diagonal); // KLU factors M - gamma J: keep the diagonal present.
  }
  const int vented = ventedMassSlot();
  auto rowsAndColumns = [&](const ConduitEntry &entry, std::array<int, 6> &rows,
                            std::array<int, 4> &columns) {
    const int from = chambers_[entry.spec.from].slot;
    const int to = chambers_[entry.spec.to].slot;
    const bool toReservoir = from < 0 || to < 0;
    rows = {from,
            from < 0 ? -1 : from + 1,
            to,
            to < 0 ? -1 : to + 1,
            toReservoir ? vented : -1,
            toReservoir ? vented + 1 : -1};
    columns = {from, from < 0 ? -1 : from + 1, to, to < 0 ? -1 : to + 1};
  };
  for (const auto &entry : conduits_) {
    std::array<int, 6> rows{};
    std::array<int, 4> columns{};
    rowsAndColumns(entry, rows, columns);
    for (const int r : rows) {
      for (const int c : columns) {
        if (r >= 0 && c >= 0) {
          entries.emplace_back(c, r);
        }
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  pattern_.size = n;
  pattern_.columnStart.assign(n + 1, 0);
  pattern_.rowIndex.clear();
  pattern_.rowIndex.reserve(entries.size());
  for (const auto &[column, row] : entries) {
    pattern_.columnStart[column + 1]++;
    pattern_.rowIndex.push_back(row);
  }
  for (std::size_t c = 0; c < n; ++c) {
    pattern_.columnStart[c + 1] += pattern_.columnStart[c];
  }
  auto position = [&](int row, int column) -> std::int64_t {
    if (row < 0 || column < 0) {
      return -1;
    }
    const auto begin = pattern_.rowIndex.begin() + pattern_.columnStart[column];
    const auto end = pattern_.rowIndex.begin() + pattern_.columnStart[column + 1];
    const auto it = std::lower_bound(begin, end, row);
    return static_cast<std::int64_t>(it - pattern_.rowIndex.begin());
  };
  conduitEntries_.assign(conduits_.size(), {});
  for (std::size_t k = 0; k < conduits_.size(); ++k) {
    std::array<int, 6> rows{};
    std::array<int, 4> columns{};
    rowsAndColumns(conduits_[k], rows, columns);
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 4; ++c) {
        conduitEntries_[k][static_cast<std::size_t>(r) * 4 + static_cast<std::size_t>(c)] =
            position(rows[r], columns[c]);
      }
    }
  }
  patternBuilt_ = true;
}

const SparsePattern &ChamberNetwork::jacobianPattern() const {
  if (!patternBuilt_) {
    buildPattern();
  }
  return pattern_;
}

void ChamberNetwork::implicitJacobian(double t, std::span<const double> y, std::span<double> values) const {
  (void)jacobianPattern();
  std::fill(values.begin(), values.end(), 0.0);
  updateChamberStates(t, y);
  // Once per chamber, not once per conduit end.
  sensitivities_.resize(chambers_.size());
  for (int i = 0; i < chamberCount(); ++i) {
    sensitivities_[static_cast<std::size_t>(i)] = sensitivity(i);
  }
  for (int k = 0; k < conduitCount(); ++k) {
    const ConduitEvaluation e = evaluateConduit(k, true);
    const auto &where = conduitEntries_[static_cast<std::size_t>(k)];
    const bool fromReservoir = chambers_[conduits_[k].spec.from].slot < 0;
    // Column order: (m_from, U_from, m_to, U_to).
    const double dF[4] = {e.dMassFlowFrom[0], e.dMassFlowFrom[1], e.dMassFlowTo[0], e.dMassFlowTo[1]};
    const double dE[4] = {e.dEnergyFlowFrom[0], e.dEnergyFlowFrom[1], e.dEnergyFlowTo[0], e.dEnergyFlowTo[1]};
    if (!std::all_of(std::begin(dF), std::end(dF), [](double d) { return std::isfinite(d); }) ||
        !std::all_of(std::begin(dE), std::end(dE), [](double d) { return std::isfinite(d); })) {
      throw SolverError(nonFiniteFlow(k, "flow derivative"));
    }
    // Row order: m_from, U_from, m_to, U_to, vented mass, vented energy (flow into a reservoir).
    const double ventSign = fromReservoir ? -1.0 : 1.0;
    for (int c = 0; c < 4; ++c) {
      const double rowValues[6] = {-dF[c], -dE[c], dF[c], dE[c], ventSign * dF[c], ventSign * dE[c]};
      for (int r = 0; r < 6; ++r) {
        const std::int64_t index = where[static_cast<std::size_t>(r) * 4 + static_cast<std::size_t>(c)];
        if (index >= 0) {
          values[static_cast<std::size_t>(index)] += rowValues[r];
        }
      }
    }
  }
}

void ChamberNetwork::rootFunctions(double /*t*/, std::span<const double> y, std::span<double> g) const {
  for (int b = 0; b < bodyCount(); ++b) {
    const auto &body = bodies_[b];
    g[b] = body.exited ? 1.0 : y[body.slot] - body.spec.travel;
  }
}

std::string ChamberNetwork::fireRoot(int i, double /*t*/, std::span<double> y) {
  auto &body = bodies_.at(i);
  body.exited = true;
  y[body.slot] = std::max(y[body.slot], body.spec.travel);
  std::string event = body.spec.exitEvent();
  fireEvent(event);
  return event;
}

void ChamberNetwork::fireEvent(const std::string &event) {
  for (auto &entry : conduits_) {
    if (entry.spec.opensOn == event) {
      entry.open = true;
    }
  }
}

NetworkDynamicState ChamberNetwork::dynamicState() const {
  NetworkDynamicState saved;
  for (const auto &entry : chambers_) {
    saved.chambers.push_back(
        {entry.chargeVolume, entry.externalVolume, entry.externalRate, entry.externalTime});
    saved.chambersAdded.push_back(static_cast<char>(entry.addedDuringRun));
  }
  for (const auto &entry : conduits_) {
    saved.conduitsOpen.push_back(static_cast<char>(entry.open));
    saved.conduitGeometry.push_back(entry.spec.geometry);
  }
  for (const auto &entry : bodies_) {
    saved.bodiesExited.push_back(static_cast<char>(entry.exited));
  }
  saved.sources = {detonatedMass_, detonatedEnergy_, addedMass_, addedEnergy_};
  return saved;
}

void ChamberNetwork::restoreDynamicState(const NetworkDynamicState &saved) {
  if (saved.chambers.size() != chambers_.size() || saved.conduitsOpen.size() != conduits_.size() ||
      saved.bodiesExited.size() != bodies_.size() || saved.chambersAdded.size() != chambers_.size() ||
      saved.conduitGeometry.size() != conduits_.size()) {
    throw Error("gas network state: " + std::to_string(saved.chambers.size()) + " chambers, " +
                std::to_string(saved.conduitsOpen.size()) + " conduits and " +
                std::to_string(saved.bodiesExited.size()) + " bodies saved, the network has " +
                std::to_string(chambers_.size()) + ", " + std::to_string(conduits_.size()) + " and " +
                std::to_string(bodies_.size()));
  }
  for (std::size_t i = 0; i < chambers_.size(); ++i) {
    auto &entry = chambers_[i];
    entry.chargeVolume = saved.chambers[i][0];
    entry.externalVolume = saved.chambers[i][1];
    entry.externalRate = saved.chambers[i][2];
    entry.externalTime = saved.chambers[i][3];
    entry.addedDuringRun = saved.chambersAdded[i] != 0;
  }
  for (std::size_t k = 0; k < conduits_.size(); ++k) {
    conduits_[k].open = saved.conduitsOpen[k] != 0;
    const ConduitGeometry &g = saved.conduitGeometry[k];
    const ConduitGeometry &now = conduits_[k].spec.geometry;
    if (g.inletArea != now.inletArea || g.outletArea != now.outletArea || g.length != now.length ||
        g.hydraulicDiameter != now.hydraulicDiameter || g.darcyFriction != now.darcyFriction) {
      setConduitGeometry(static_cast<int>(k), g);
    }
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    bodies_[b].exited = saved.bodiesExited[b] != 0;
  }
  detonatedMass_ = saved.sources[0];
  detonatedEnergy_ = saved.sources[1];
  addedMass_ = saved.sources[2];
  addedEnergy_ = saved.sources[3];
}

void ChamberNetwork::applyDetonation(const DetonationEvent &event, std::span<double> y) {
  auto &entry = chambers_.at(event.chamber);
  // The released volume joins the gas at once: no wall moves, so no work is done.
  entry.chargeVolume -= event.volume;
  if (entry.chargeVolume < 1e-12 * entry.initialChargeVolume) {
    entry.chargeVolume = 0.0; // the last cell: no round-off residue of the sum
  }
  double volume = 0.0;
  double rate = 0.0;
  volumeOf(entry, event.time, y, volume, rate);
  volume -= entry.chargeVolume;
  const double mass = y[entry.slot] + event.mass;
  const double specificEnergy = event.specificEnergy > 0.0
                                    ? event.specificEnergy
                                    : eos_->internalEnergy(mass / volume, event.temperature);
  y[entry.slot] = mass;
  y[entry.slot + 1] += event.mass * specificEnergy;
  detonatedMass_ += event.mass;
  detonatedEnergy_ += event.mass * specificEnergy;
  if (!event.completes.empty()) {
    fireEvent(event.completes);
  }
}

NetworkBalance ChamberNetwork::balance(double /*t*/, std::span<const double> y) const {
  if (y.size() != stateSize()) {
    throw Error("balance: the state has " + std::to_string(y.size()) + " entries, the network " +
                std::to_string(stateSize()) + " (carry it over after a change)");
  }
  NetworkBalance b;
  const auto y0 = initialState();
  for (const auto &entry : chambers_) {
    if (entry.slot >= 0) {
      if (!entry.addedDuringRun) {
        b.initialMass += y0[entry.slot];
        b.initialEnergy += y0[entry.slot + 1];
      }
      b.gasMass += y[entry.slot];
      b.gasEnergy += y[entry.slot + 1];
    }
  }
  const int vented = ventedMassSlot();
  b.detonatedMass = detonatedMass_;
  b.detonatedEnergy = detonatedEnergy_;
  b.addedMass = addedMass_;
  b.addedEnergy = addedEnergy_;
  b.ventedMass = y[vented];
  b.ventedEnergy = y[vented + 1];
  b.work = y[vented + 2];
  return b;
}

} // namespace blast::gas
