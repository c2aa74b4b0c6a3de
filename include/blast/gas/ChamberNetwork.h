#pragma once
// The gas network as one ODE system (in the spirit of Cantera's ReactorNet): chambers carry
// mass m_i and internal energy U_i,
//   dm_i/dt = sum_in mdot - sum_out mdot + mdot_det,
//   dU_i/dt = sum_in mdot h0_up - sum_out mdot h0_i - P_i dV_i/dt + Qdot_det,
// conduits carry steady quasi-1D flows, bodies move walls. The right-hand side is split for an
// IMEX integrator: conduit exchange (stiff) is the implicit part with an analytic sparse
// Jacobian; wall work and body motion are the explicit part; detonations are instantaneous
// sources applied between steps.
//
// State vector layout: (m, U) for each non-reservoir chamber and (travel, velocity) for each body,
// in the order they were added; then the accumulators (vented mass, vented energy, work). A
// network grown during a run appends to that order, so an earlier state is a prefix of the new
// one up to its accumulators (carryState). Not thread-safe: the right-hand side keeps scratch
// space.
//
// Growing during a run (a coupled solid adds crack chambers and crack conduits): between two
// NetworkIntegrator::advanceTo calls, addChamber, addConduit and addBody may be called, then
// NetworkIntegrator::restart() (advanceTo also notices a structural change by itself). Existing
// chambers keep their m and U, bodies their travel and velocity, the accumulators theirs; a new
// chamber starts with the gas of its spec (pressure, temperature, volume at that time), booked in
// the balance as added by network changes. A crack that closes is a conduit set closed
// (setConduitOpen); nothing is ever removed. Charges cannot be added during a run.
#include "blast/gas/Chamber.h"
#include "blast/gas/Conduit.h"
#include "blast/gas/ConduitAtlas.h"
#include "blast/gas/ConduitCharacteristic.h"
#include "blast/gas/Detonation.h"
#include "blast/gas/EquationOfState.h"
#include "blast/gas/FlowTables.h"
#include "blast/gas/GasViscosity.h"
#include "blast/gas/MovingBody.h"
#include "blast/gas/NetworkBalance.h"
#include "blast/gas/RealGasCharacteristic.h"

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace blast::gas {

// Compressed-sparse-column pattern of the implicit Jacobian.
struct SparsePattern {
  std::size_t size = 0;
  std::vector<std::int64_t> columnStart; // size + 1 entries
  std::vector<std::int64_t> rowIndex;    // one per nonzero
};

// What changes in a network during a run besides the state vector: the explosive left in each
// chamber, the external volume laws, which conduits are open and bodies gone, and the booked
// sources. Saved in a restart file; restored into a network built the same way.
struct NetworkDynamicState {
  std::vector<std::array<double, 4>> chambers; // charge volume, external volume, rate, time
  std::vector<char> chambersAdded;             // added during the run (its gas booked as added)
  std::vector<char> conduitsOpen;
  std::vector<ConduitGeometry> conduitGeometry; // as a coupling last set it
  std::vector<char> bodiesExited;
  std::array<double, 4> sources{}; // detonated mass and energy, added mass and energy
};

class ChamberNetwork {
public:
  ChamberNetwork(std::shared_ptr<const EquationOfState> eos, FlowMode mode);

  // Building the network; chambers, conduits and bodies may also be added during a run (above).
  int addChamber(const ChamberSpec &spec, VolumeLaw law = VolumeLaw::constant);
  int addConduit(const ConduitSpec &spec);
  int addBody(const BodySpec &body);
  void addCharge(const ChargeSpec &charge);

  // Coupling: a chamber with VolumeLaw::external has volume `volume` at `time` and changes at
  // `volumeRate` from then on (V(t) = volume + volumeRate (t - time)), so its P dV work is that of
  // a continuous, piecewise linear volume when each call continues the previous one. It starts
  // (at the start of the run, or when added during it) with its spec's gas in its spec's volume.
  void setExternalVolume(int chamber, double time, double volume, double volumeRate);
  // The volume an external chamber's initial gas fills (its spec's volume), for a chamber whose
  // volume is only known once the solid around it exists; before the integrator starts.
  void setInitialVolume(int chamber, double volume);
  // A conduit's geometry changed (a crack opened): rebuilds its flow characteristics.
  void setConduitGeometry(int conduit, const ConduitGeometry &geometry);
  void setConduitOpen(int conduit, bool open);
  [[nodiscard]] bool conduitOpen(int conduit) const;
  // The gas viscosity used by conduits whose friction follows the Reynolds number.
  void setViscosity(const GasViscosity &viscosity) { viscosity_ = viscosity; }
  [[nodiscard]] const GasViscosity &viscosity() const { return viscosity_; }
  // Conduits with friction and an area change (cracks) take their characteristics from shared
  // dimensionless tables (ConduitAtlas, interpolation error ~4e-5 of the choked flux at the default
  // step): a geometry update then costs a blend of four tables instead of a rebuild from the ODE.
  // Applies to conduits added or updated afterwards.
  void shareCrackCharacteristics(double logStep = 0.025);

  // Real-gas flow tables built from the duct ODE so far (each costs milliseconds; conduits of equal
  // shape share one; a conduit's blend of two of them, CharacteristicResolution::gridStep, is its own).
  [[nodiscard]] std::size_t realGasTableCount() const { return tables_.realGasTableCount(); }
  [[nodiscard]] std::size_t stateSize() const;
  [[nodiscard]] std::vector<double> initialState() const;
  [[nodiscard]] int chamberCount() const { return static_cast<int>(chambers_.size()); }
  [[nodiscard]] int conduitCount() const { return static_cast<int>(conduits_.size()); }
  [[nodiscard]] int bodyCount() const { return static_cast<int>(bodies_.size()); }
  [[nodiscard]] const ChamberSpec &chamber(int i) const { return chambers_.at(i).spec; }
  [[nodiscard]] VolumeLaw volumeLaw(int i) const { return chambers_.at(i).law; }
  [[nodiscard]] const ConduitSpec &conduit(int k) const { return conduits_.at(k).spec; }
  [[nodiscard]] const BodySpec &body(int b) const { return bodies_.at(b).spec; }
  [[nodiscard]] int findChamber(const std::string &name) const; // -1 if none; O(1)
  [[nodiscard]] const EquationOfState &eos() const { return *eos_; }
  [[nodiscard]] FlowMode flowMode() const { return mode_; }
  // Index in the state vector of chamber i's mass (energy at +1), or -1 for a reservoir.
  [[nodiscard]] int chamberSlot(int i) const { return chambers_.at(i).slot; }
  [[nodiscard]] int bodySlot(int b) const { return bodies_.at(b).slot; }
  // Magnitudes of each state component, for absolute tolerances.
  [[nodiscard]] std::vector<double> stateScales() const;
  // Changes whenever the state layout or the Jacobian pattern does (a chamber, conduit, body or
  // charge added): an integrator holding a state of an older version must carry it over.
  [[nodiscard]] std::uint64_t structureVersion() const { return structureVersion_; }
  // Carries `y`, a state of an earlier layout of this network, into the current layout at time t:
  // the entries it has keep their values exactly; chambers added since get the gas of their spec
  // (booked as added by network changes: call this once per change), bodies start at rest.
  [[nodiscard]] std::vector<double> carryState(double t, std::span<const double> y);

  // Observers. chamberState and conduitFlow evaluate the whole network for one item; observe and
  // chamberStates evaluate it once for all (O(chambers + conduits)): use them for records.
  [[nodiscard]] ChamberState chamberState(int i, double t, std::span<const double> y) const;
  [[nodiscard]] ConduitFlow conduitFlow(int k, double t, std::span<const double> y) const;
  [[nodiscard]] std::vector<ChamberState> chamberStates(double t, std::span<const double> y) const;
  void observe(double t, std::span<const double> y, std::vector<ChamberState> &chambers,
               std::vector<ConduitFlow> &conduits) const;
  [[nodiscard]] double bodyKineticEnergy(int b, std::span<const double> y) const;
  [[nodiscard]] bool bodyHasExited(int b) const { return bodies_.at(b).exited; }
  [[nodiscard]] NetworkBalance balance(double t, std::span<const double> y) const;

  // The split right-hand side.
  void implicitRhs(double t, std::span<const double> y, std::span<double> ydot) const;
  void explicitRhs(double t, std::span<const double> y, std::span<double> ydot) const;
  [[nodiscard]] const SparsePattern &jacobianPattern() const;
  // d(implicitRhs)/dy in the pattern's order (one value per nonzero).
  void implicitJacobian(double t, std::span<const double> y, std::span<double> values) const;

  // State events (roots): a body reaching the end of its travel.
  [[nodiscard]] int rootCount() const { return static_cast<int>(bodies_.size()); }
  void rootFunctions(double t, std::span<const double> y, std::span<double> g) const;
  // Fires root i: the body leaves, conduits waiting on its event open. Returns the event name.
  std::string fireRoot(int i, double t, std::span<double> y);
  // Scheduled events: every detonation cell in time order.
  [[nodiscard]] const std::vector<DetonationEvent> &detonations() const { return detonations_; }
  // Adds the cell's mass and energy and gives its explosive's volume to the gas (a step of the
  // gas volume, no P dV work: the products fill the space the solid explosive held); a
  // charge's last cell fires its `<name>_detonated` event.
  void applyDetonation(const DetonationEvent &event, std::span<double> y);
  // Volume of chamber i's explosive not yet detonated (m^3).
  [[nodiscard]] double chargeVolume(int i) const { return chambers_.at(i).chargeVolume; }
  // Chamber i's enclosed volume at t = 0 (m^3; 0 for one that takes its volume from outside, not
  // known before its solid is, and for a reservoir).
  [[nodiscard]] double initialEnclosure(int i) const;
  // Opens the conduits waiting on `event`.
  void fireEvent(const std::string &event);
  [[nodiscard]] NetworkDynamicState dynamicState() const;
  // Throws blast::Error unless `saved` has this network's chambers, conduits and bodies.
  void restoreDynamicState(const NetworkDynamicState &saved);

private:
  struct ChamberEntry {
    ChamberSpec spec;
    VolumeLaw law = VolumeLaw::constant;
    int slot = -1; // -1: reservoir
    int body = -1; // VolumeLaw::body: the body that moves its wall
    double externalVolume = 0.0;
    double externalRate = 0.0;
    double externalTime = 0.0;
    ChamberState fixed;          // reservoirs: their constant state
    double initialDensity = 0.0; // kg/m^3, from the spec's pressure and temperature
    double initialEnergy = 0.0;  // J/kg
    bool addedDuringRun = false; // its gas is booked as added, not initial
    // Volume of the explosive not yet detonated (m^3): the gas holds the rest of the chamber.
    double chargeVolume = 0.0;
    double initialChargeVolume = 0.0;
  };
  struct ConduitEntry {
    ConduitSpec spec;
    bool open = true;
    // Shared by every conduit of the same A2/A1 and fL/D (FlowTables).
    std::shared_ptr<const ConduitCharacteristic> forward;
    mutable std::shared_ptr<const ConduitCharacteristic> reverse; // built on first use
    // A real gas (EOS not isPerfectGas()): Phi(Pb/P0, ln Z0) instead of the two above, shared by
    // every conduit of the same A2/A1 and fL/D (the dimensionless flux depends on nothing else).
    std::shared_ptr<const RealGasCharacteristic> realForward;
    mutable std::shared_ptr<const RealGasCharacteristic> realReverse;
  };
  struct BodyEntry {
    BodySpec spec;
    int slot = -1;
    bool exited = false;
  };
  // State of chamber i and its derivatives with respect to its (m, U).
  struct ChamberSensitivity {
    double dPressure[2] = {0, 0};
    double dDensitySound[2] = {0, 0}; // d(rho c0)
    double dEnthalpy[2] = {0, 0};
    double dNonIdeality[2] = {0, 0}; // d ln Z (real gas)
  };
  struct ConduitEvaluation {
    ConduitFlow flow;
    double dMassFlowFrom[2] = {0, 0}; // w.r.t. (m, U) of `from`
    double dMassFlowTo[2] = {0, 0};
    double dEnergyFlowFrom[2] = {0, 0};
    double dEnergyFlowTo[2] = {0, 0};
  };

  // Fills thermo_ for every chamber from the state vector.
  void updateChamberStates(double t, std::span<const double> y) const;
  [[nodiscard]] ChamberState stateAt(int i) const; // from thermo_
  [[noreturn]] void reportNonPhysical() const;
  // The chamber's own volume and rate (m^3, m^3/s); the gas has `volume - chargeVolume`.
  void volumeOf(const ChamberEntry &entry, double t, std::span<const double> y, double &volume,
                double &rate) const;
  // The volume a chamber's initial gas fills when it enters the state at time t.
  [[nodiscard]] double entryVolume(const ChamberEntry &entry, double t, std::span<const double> y) const;
  [[nodiscard]] ChamberSensitivity sensitivity(int i) const;
  // A conduit's flow direction now (from the higher pressure), its inlet area that way and Pb/P0.
  struct FlowDirection {
    bool forward = true;
    std::size_t up = 0, down = 0;
    double area = 0.0;  // m^2
    double ratio = 1.0; // Pb/P0
  };
  [[nodiscard]] FlowDirection flowDirection(const ConduitEntry &entry) const;
  [[nodiscard]] ConduitEvaluation evaluateConduit(int k, bool withDerivatives) const;
  static void fluxDerivatives(ConduitEvaluation &result, bool forward, double scale, double densitySound,
                              double massFlux, double densitySoundGain, double ratioSlope,
                              double nonIdealitySlope, double ratio, const ChamberState &up,
                              const ChamberSensitivity &du, const ChamberSensitivity &dd);
  // The right-hand side's hot path: mass and energy flow only.
  void conduitMassFlow(int k, double &massFlow, double &energyFlow) const;
  // The same two for a real gas: the flux also depends on the upstream chamber's ln Z.
  [[nodiscard]] ConduitEvaluation evaluateRealGasConduit(int k, bool withDerivatives) const;
  void realGasMassFlow(int k, double &massFlow, double &energyFlow) const;
  [[nodiscard]] const RealGasCharacteristic &realGasReverse(const ConduitEntry &entry) const;
  [[nodiscard]] std::string nonFiniteFlow(int conduit, const char *what) const;
  void buildCharacteristics(ConduitEntry &entry) const;
  [[nodiscard]] const ConduitCharacteristic &reverseCharacteristic(const ConduitEntry &entry) const;
  void buildPattern() const;
  [[nodiscard]] int ventedMassSlot() const;
  void structureChanged();

  std::shared_ptr<const EquationOfState> eos_;
  FlowMode mode_;
  bool realGas_ = false;      // conduits follow the EOS's own isentrope (not the perfect-gas forms)
  mutable FlowTables tables_; // shared by the conduits; built as conduits ask
  GasViscosity viscosity_;
  std::vector<ChamberEntry> chambers_;
  std::vector<ConduitEntry> conduits_;
  std::vector<BodyEntry> bodies_;
  std::vector<DetonationEvent> detonations_;
  std::unordered_map<std::string, int> chamberNames_;
  double detonatedMass_ = 0.0;
  double detonatedEnergy_ = 0.0;
  double addedMass_ = 0.0;   // kg, gas of chambers added during a run
  double addedEnergy_ = 0.0; // J
  int dynamicSlots_ = 0;     // state entries before the accumulators
  std::uint64_t structureVersion_ = 0;

  // Scratch, reused by every right-hand side evaluation: the chambers' states as structure of
  // arrays (one batched EOS call per evaluation).
  struct ChamberArrays {
    std::vector<double> mass, energy, volume, volumeRate, density, specificEnergy, temperature, pressure,
        soundSpeed, enthalpy;
    std::vector<double> nonIdeality; // ln Z = ln(P / (rho R T)), real gas only
  };
  mutable ChamberArrays thermo_;
  mutable SparsePattern pattern_;
  mutable bool patternBuilt_ = false;
  // For each conduit: positions in the value array of its 4 (rows) x 4 (columns) block and of the
  // accumulator rows; -1 where the entry does not exist.
  mutable std::vector<std::array<std::int64_t, 24>> conduitEntries_;
  mutable std::vector<ChamberSensitivity> sensitivities_; // filled by implicitJacobian
};

} // namespace blast::gas
